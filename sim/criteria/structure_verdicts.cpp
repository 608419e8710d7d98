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

Verdict members_ultimate(const StructureResult& r) {
  return members(r, make_verdict("seat.members.ultimate", "no failure under ultimate load (14 CFR 25.305(b))",
                                 "No seat member reaches its ultimate strength", "Pa"),
                 {&ElementMargin::margin_ultimate, &ElementMargin::stress, &ElementMargin::ultimate, "ultimate strength"});
}

Verdict members_elongation(const StructureResult& r) {
  return members(r, make_verdict("seat.members.elongation", "no failure under ultimate load (14 CFR 25.305(b))",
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
Verdict permanent_set(const StructureResult& r) {
  Verdict v = make_verdict("25.562(c)(8)", "14 CFR 25.562(c)(8), 25.561(d); limits from the deck (AC 25.562-1B)",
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
  Verdict v = make_verdict("seat.rupture", "no failure under ultimate load (14 CFR 25.305(b), 25.561(b))",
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

void judge_structure(const StructureResult& r, std::vector<Verdict>& verdicts, std::vector<ModelWarning>& warnings) {
  if (r.seat == SeatStructure::FiniteElement) {
    verdicts.push_back(members_ultimate(r));
    verdicts.push_back(members_elongation(r));
    verdicts.push_back(permanent_set(r));
    verdicts.push_back(attachments(r, "support", make_verdict("25.562(c)(7)", "14 CFR 25.562(c)(7)",
                                                              "Every seat attachment holds (fitting factor × peak load ≤ allowable)",
                                                              "N")));
    if (r.breakable_elements > 0) verdicts.push_back(no_rupture(r));
    if (any_of_kind(r, "fitting"))
      verdicts.push_back(attachments(r, "fitting", make_verdict("seat.fittings", "fitting strength (fitting factor, 14 CFR 25.625)",
                                                                "Every fitting holds (fitting factor × peak load ≤ allowable)", "N")));
    warn_elastic_past_yield(r, warnings);
    warn_curve_past_ultimate(r, warnings);
  } else if (r.seat == SeatStructure::Rigid) {
    Verdict v = make_verdict("25.562(c)(7)", "14 CFR 25.562(c)(7)", "Every seat attachment holds", "N");
    v.note = "not assessed: the seat is rigid, its attachments are not modelled";
    verdicts.push_back(v);
  }
  if (any_of_kind(r, "anchor"))
    verdicts.push_back(attachments(r, "anchor", make_verdict("seat.belt_anchors", "belt anchorage strength (fitting factor, 14 CFR 25.625)",
                                                             "Every belt anchor holds (fitting factor × peak load ≤ allowable)", "N")));
}

}  // namespace sim
