#include "sim/criteria/structure_verdicts.h"

#include <cmath>
#include <algorithm>

#include "sim/core/number_text.h"

namespace sim {
namespace {

std::string mpa(double pa) { return number_text(pa / 1e6, 4) + " MPa"; }

// "1, 2 and 5" (at most 8 named, then "... (31 in all)").
std::string id_list(const std::vector<std::string>& ids) {
  std::string out;
  const size_t shown = std::min<size_t>(ids.size(), 8);
  for (size_t i = 0; i < shown; ++i) out += (i == 0 ? "" : i + 1 == ids.size() ? " and " : ", ") + ids[i];
  if (ids.size() > shown) out += ", ... (" + std::to_string(ids.size()) + " in all)";
  return out;
}

// One verdict over many items, each with an optional margin: the worst item gives the value, the
// limit, the time and the place; pass only when every item was assessed. An item can also be
// not credible (an elastic model past yield): it is not assessed either way.
struct Item {
  std::string name;                  // "12", "node 3", "lap.lap_left"
  std::optional<double> margin;      // empty: not assessed
  double value = 0.0, limit = 0.0;   // at the worst point
  double time = 0.0;
  std::string where;
  bool not_credible = false;         // the model of this item is past its assumption
};

// `items` name what the verdict covers ("elements"); `missing_what` what an item may lack.
Verdict over_items(Verdict v, const std::vector<Item>& items, const std::string& noun, const std::string& missing_what) {
  const Item* worst = nullptr;
  std::vector<std::string> missing, not_credible;
  for (const Item& it : items) {
    if (it.not_credible) not_credible.push_back(it.name);
    else if (!it.margin) missing.push_back(it.name);
    else if (!worst || *it.margin < *worst->margin) worst = &it;
  }
  if (worst) {
    v.value = worst->value;
    v.limit = worst->limit;
    v.time = worst->time;
    v.where = worst->where;
  }
  const bool failed = worst && *worst->margin < 0.0;
  const bool open = !missing.empty() || !not_credible.empty();
  if (failed) v.pass = false;
  else if (!open && worst) v.pass = true;
  std::vector<std::string> why;
  if (!missing.empty()) why.push_back(noun + " " + id_list(missing) + " have no " + missing_what);
  if (!not_credible.empty())
    why.push_back(noun + " " + id_list(not_credible) + " are declared elastic and passed their yield, so their "
                  "stresses cannot decide it (run them elastic-plastic)");
  if (open) {
    v.note = failed ? "also not assessed: " : "not assessed: ";
    for (size_t i = 0; i < why.size(); ++i) v.note += (i ? "; " : "") + why[i];
  } else if (worst) {
    v.note = "worst margin of safety " + number_text(*worst->margin, 3);
  }
  return v;
}

Verdict make_verdict(std::string id, std::string requirement, std::string title, std::string unit) {
  Verdict v;
  v.id = std::move(id);
  v.requirement = std::move(requirement);
  v.title = std::move(title);
  v.unit = std::move(unit);
  return v;
}

// The verdict of check `key`: named, titled and cited by the rule's requirement that judges it,
// else by the check's own key and wording.
Verdict check_verdict(const Regulation& rule, const std::string& key, std::string requirement, std::string title,
                      std::string unit) {
  for (const Requirement& r : rule.requirements)
    if (r.judges == Judges::Seat && r.check == key) {
      Verdict v = make_verdict(r.key, r.citation, r.title, std::move(unit));
      v.limit = r.limit;
      v.higher_is_worse = r.higher_is_worse;
      v.source = r.source;
      return v;
    }
  return make_verdict(key, std::move(requirement), std::move(title), std::move(unit));
}

const Requirement* asks(const Regulation& rule, const std::string& key) {
  for (const Requirement& r : rule.requirements)
    if (r.judges == Judges::Seat && r.check == key) return &r;
  return nullptr;
}

// A member verdict: each element's margin of one kind at its worst section point.
struct MemberCheck {
  std::optional<double> (ElementMargin::*margin)() const;
  SectionPeak ElementMargin::*peak;
  std::optional<double> ElementMargin::*allowable;
  std::string missing;  // "ultimate strength"
};

Verdict members(const StructureResult& r, Verdict v, const MemberCheck& check) {
  std::vector<Item> items;
  for (const ElementMargin& e : r.elements) {
    const SectionPeak& peak = e.*check.peak;
    items.push_back({std::to_string(e.element), (e.*check.margin)(), std::abs(peak.value), (e.*check.allowable).value_or(0.0),
                     peak.time, section_point_text(e.element, peak), e.elastic_past_yield()});
  }
  return over_items(v, items, "elements", check.missing);
}

Verdict members_ultimate(const StructureResult& r, const Regulation& rule) {
  return members(r, check_verdict(rule, "seat.members.ultimate", "14 CFR 25.305(b)",
                                  "No seat member reaches its ultimate strength", "Pa"),
                 {&ElementMargin::margin_ultimate, &ElementMargin::stress, &ElementMargin::ultimate, "ultimate strength"});
}

Verdict members_elongation(const StructureResult& r, const Regulation& rule) {
  return members(r, check_verdict(rule, "seat.members.elongation", "14 CFR 25.305(b)",
                                  "No seat member reaches its elongation at break", "1"),
                 {&ElementMargin::margin_elongation, &ElementMargin::strain, &ElementMargin::elongation,
                  "elongation at break"});
}

Verdict attachments(const StructureResult& r, const std::string& kind, Verdict v) {
  std::vector<Item> items;
  for (const AttachmentLoad& a : r.attachments)
    if (a.kind == kind)
      items.push_back({a.name, a.margin(), a.fitting_factor * a.peak, a.allowable.value_or(0.0), a.time,
                       a.kind + " " + a.name + (a.fitting_factor != 1.0 ? ", fitting factor " + number_text(a.fitting_factor, 3) : "")});
  return over_items(v, items, kind == "support" ? "supports at" : kind == "fitting" ? "fittings at" : "anchors",
                    "allowable load");
}

bool any_of_kind(const StructureResult& r, const std::string& kind) {
  return std::any_of(r.attachments.begin(), r.attachments.end(), [&kind](const AttachmentLoad& a) { return a.kind == kind; });
}

// 25.562(c)(8): the points with a limit; points without one are reported, not judged.
Verdict permanent_set(const StructureResult& r, const Regulation& rule) {
  Verdict v = check_verdict(rule, "seat.permanent_set", "limits from the deck (AC 25.562-1B)",
                            "The seat's permanent deformation stays within its limits (no impeded evacuation)", "m");
  if (!r.springback_requested) {
    v.note = "not assessed: no permanent-set points declared (seat.permanent_set)";
    return v;
  }
  if (!r.springback_failure.empty()) {
    v.note = "not assessed: " + r.springback_failure;
    return v;
  }
  std::vector<Item> items;
  for (const PermanentSet& p : r.permanent_set)
    if (p.limit)
      items.push_back({p.name, *p.limit / std::max(p.value, 1e-300) - 1.0, p.value, *p.limit, 0.0,
                       p.name + " (node " + std::to_string(p.node) + ", " + p.direction + ")"});
  if (items.empty()) {
    v.note = "not assessed: no permanent-set point has a limit";
    return v;
  }
  v = over_items(v, items, "points", "limit");
  v.time = r.assessed_until;  // after the event
  return v;
}

// Any rupture fails the seat, whatever the margins say (a member declared elastic that broke is
// not credible as a stress, but the model did break it). Listed only where an element can break.
Verdict no_rupture(const StructureResult& r) {
  Verdict v = make_verdict("seat.rupture", "14 CFR 25.305(b), 25.561(b)",
                           "No seat element or fitting breaks (rupture laws)", "1");
  if (r.ruptures.empty()) {
    v.pass = true;
    v.note = "none of the " + std::to_string(r.breakable_elements) + " elements with a rupture law reached it";
    return v;
  }
  const RuptureEvent& first = r.ruptures.front();
  v.pass = false;
  v.unit = first.unit;
  v.value = first.value;
  v.limit = first.limit;
  v.time = first.time;
  v.where = first.where;
  v.note = std::to_string(r.ruptures.size()) + (r.ruptures.size() == 1 ? " element broke" : " elements broke") +
           ", the first by its " + first.cause;
  return v;
}

std::string element_text(const AbsorberStroke& a) { return "absorber element " + std::to_string(a.element); }

// No absorber bottoms: each strokes less than it has. One that bottomed fails it (its load went
// on into the structure, solid); one without a stroke given leaves it open.
Verdict absorber_travel(const StructureResult& r, Verdict v) {
  if (r.absorbers.empty()) {
    v.note = std::string("not assessed: ") + (r.seat == SeatStructure::Rigid ? "the seat is rigid, " : "") +
             "no energy absorber is modelled";
    return v;
  }
  const AbsorberStroke* worst = nullptr;
  std::vector<std::string> missing;
  for (const AbsorberStroke& a : r.absorbers) {
    if (!a.available) {
      missing.push_back(std::to_string(a.element));
      continue;
    }
    const auto used = [](const AbsorberStroke& x) { return x.bottomed ? 2.0 : x.peak / *x.available; };
    if (!worst || used(a) > used(*worst)) worst = &a;
  }
  if (worst) {
    v.value = worst->peak;
    v.limit = *worst->available;
    v.time = worst->time;
    v.where = element_text(*worst) + (worst->bottomed ? ", bottomed" : "");
  }
  const bool failed = worst && worst->bottomed;
  if (failed) v.pass = false;
  else if (worst && missing.empty()) v.pass = true;
  if (!missing.empty())
    v.note = std::string(failed ? "also not assessed: " : "not assessed: ") + "absorber elements " + id_list(missing) +
             " have no stroke available (max_stroke)";
  else if (worst)
    v.note = "largest stroke used " + number_text(100.0 * worst->peak / *worst->available, 3) + " % of the stroke available";
  return v;
}

// Every absorber has at least the requirement's stroke (a minimum of its design, not of the run).
Verdict absorber_stroke(const StructureResult& r, Verdict v) {
  if (r.seat == SeatStructure::Rigid) {
    v.note = "not assessed: the seat is rigid, no energy absorber is modelled";
    return v;
  }
  if (r.absorbers.empty()) {
    v.value = 0.0;
    v.pass = v.limit ? std::optional<bool>(false) : std::nullopt;
    v.where = "the seat";
    v.note = "the seat has no energy absorber";
    return v;
  }
  const AbsorberStroke* least = nullptr;
  std::vector<std::string> missing;
  for (const AbsorberStroke& a : r.absorbers) {
    if (!a.available) missing.push_back(std::to_string(a.element));
    else if (!least || *a.available < *least->available) least = &a;
  }
  if (least) {
    v.value = *least->available;
    v.where = element_text(*least);
  }
  const bool failed = least && v.limit && *least->available < *v.limit;
  if (failed) v.pass = false;
  else if (least && missing.empty() && v.limit) v.pass = true;
  if (!missing.empty())
    v.note = std::string(failed ? "also not assessed: " : "not assessed: ") + "absorber elements " + id_list(missing) +
             " have no stroke available (max_stroke)";
  return v;
}

void warn_elastic_past_yield(const StructureResult& r, std::vector<ModelWarning>& warnings) {
  for (const ElementMargin& e : r.elements) {
    if (!e.elastic_past_yield()) continue;
    const double ratio = std::abs(e.stress.value) / *e.yield_for_warning;
    warnings.push_back({"seat.elastic_past_yield",
                        "element " + std::to_string(e.element) + " (" + e.material + ", declared elastic) carries " +
                            mpa(std::abs(e.stress.value)) + " at t = " + number_text(e.stress.time, 4) + " s, " +
                            number_text(ratio, 3) + " times its yield " + mpa(*e.yield_for_warning) +
                            ": an elastic member past yield, so its stress and the seat's deflection are not credible",
                        e.stress.time, "element " + std::to_string(e.element), ratio});
  }
}

// A plastic element whose stress passed its ultimate strength before its strain reached the
// elongation at break: the material curve (yield1 … tangent2) hardens past Ftu, which the
// material cannot, so its stresses there are not physical (a curve should flatten at Ftu).
void warn_curve_past_ultimate(const StructureResult& r, std::vector<ModelWarning>& warnings) {
  for (const ElementMargin& e : r.elements) {
    if (e.declared_elastic || !e.ultimate || std::abs(e.stress.value) <= *e.ultimate) continue;
    if (e.elongation && std::abs(e.strain.value) >= *e.elongation) continue;  // it broke: the margins say so
    const double ratio = std::abs(e.stress.value) / *e.ultimate;
    warnings.push_back({"seat.curve_past_ultimate",
                        "element " + std::to_string(e.element) + " (" + e.material + ") reaches " +
                            mpa(std::abs(e.stress.value)) + " at t = " + number_text(e.stress.time, 4) + " s, " +
                            number_text(ratio, 3) + " times its ultimate strength " + mpa(*e.ultimate) +
                            ", at a strain " + number_text(std::abs(e.strain.value), 3) +
                            (e.elongation ? " below its elongation at break " + number_text(*e.elongation, 3) : "") +
                            ": its stress-strain curve hardens past Ftu, so the stresses above it are not physical",
                        e.stress.time, "element " + std::to_string(e.element), ratio});
  }
}

}  // namespace

std::string section_point_text(int element, const SectionPeak& p) {
  return "element " + std::to_string(element) + ", end " + (p.end == 0 ? "i" : "j") + ", fibre (y, z) = (" +
         number_text(p.y * 1e3, 4) + ", " + number_text(p.z * 1e3, 4) + ") mm";
}

const std::vector<std::string>& seat_check_keys() {
  static const std::vector<std::string> keys = {"seat.members.ultimate", "seat.members.elongation", "seat.permanent_set",
                                                "seat.attachments",      "seat.belt_anchors",       "seat.absorber_travel",
                                                "seat.absorber_stroke"};
  return keys;
}

void judge_structure(const StructureResult& r, const Regulation& rule, std::vector<Verdict>& verdicts,
                     std::vector<ModelWarning>& warnings) {
  const auto attachments_verdict = [&] {
    return check_verdict(rule, "seat.attachments", "14 CFR 25.785(f)(3)",
                         "Every seat attachment holds (fitting factor × peak load ≤ allowable)", "N");
  };
  if (r.seat == SeatStructure::FiniteElement) {
    verdicts.push_back(members_ultimate(r, rule));
    verdicts.push_back(members_elongation(r, rule));
    if (asks(rule, "seat.permanent_set") || r.springback_requested) verdicts.push_back(permanent_set(r, rule));
    verdicts.push_back(attachments(r, "support", attachments_verdict()));
    if (r.breakable_elements > 0) verdicts.push_back(no_rupture(r));
    if (any_of_kind(r, "fitting"))
      verdicts.push_back(attachments(r, "fitting", check_verdict(rule, "seat.fittings", "14 CFR 25.625",
                                                                 "Every fitting holds (fitting factor × peak load ≤ allowable)", "N")));
    warn_elastic_past_yield(r, warnings);
    warn_curve_past_ultimate(r, warnings);
  } else if (r.seat == SeatStructure::Rigid && asks(rule, "seat.attachments")) {
    Verdict v = attachments_verdict();
    v.note = "not assessed: the seat is rigid, its attachments are not modelled";
    verdicts.push_back(v);
  }
  if (any_of_kind(r, "anchor"))
    verdicts.push_back(attachments(r, "anchor", check_verdict(rule, "seat.belt_anchors", "14 CFR 25.625",
                                                              "Every belt anchor holds (fitting factor × peak load ≤ allowable)", "N")));
  if (r.seat == SeatStructure::None) return;
  if (asks(rule, "seat.absorber_travel"))
    verdicts.push_back(absorber_travel(r, check_verdict(rule, "seat.absorber_travel", "", "", "m")));
  if (asks(rule, "seat.absorber_stroke"))
    verdicts.push_back(absorber_stroke(r, check_verdict(rule, "seat.absorber_stroke", "", "", "m")));
}

}  // namespace sim
