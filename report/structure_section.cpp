#include "report/structure_section.h"

#include <algorithm>
#include <cmath>

#include "report/build_common.h"
#include "report/display_units.h"

namespace report {
namespace {

Style margin_style(const std::optional<double>& ms) {
  if (!ms) return Style::Note;
  return *ms < 0.0 ? Style::Fail : Style::Normal;
}

std::string optional_value(const std::optional<double>& v, const char* unit, sim::UnitSystem units) {
  return v ? display_value(*v, unit, units) : "—";
}

Table margin_table(const sim::StructureResult& r, sim::UnitSystem units) {
  Table t;
  t.caption = "Margins of safety per beam element, worst first";
  t.header = {"Element", "Material", "Peak |σ|", "At", "Fty", "Ftu", "MS yield", "MS ult.", "Peak |ε|", "MS elong."};
  t.widths = {0.75, 1.3, 0.8, 0.75, 0.7, 0.7, 0.65, 0.65, 0.65, 0.65};
  t.numeric = {true, false, true, true, true, true, true, true, true, true};
  for (const sim::ElementMargin* e : sim::by_margin(r)) {
    const std::optional<double> my = e->margin_yield(), mu = e->margin_ultimate(), me = e->margin_elongation();
    t.rows.push_back({{std::to_string(e->element)},
                      {e->material + (e->declared_elastic ? " (elastic)" : "")},
                      {display_value(std::abs(e->stress.value), "Pa", units)},
                      {ms(e->stress.time)},
                      {optional_value(e->yield, "Pa", units)},
                      {optional_value(e->ultimate, "Pa", units)},
                      {margin_text(my), margin_style(my)},
                      {margin_text(mu), margin_style(mu)},
                      {format_fixed(std::abs(e->strain.value) * 100.0, 3) + " %"},
                      {margin_text(me), margin_style(me)}});
    const std::optional<double> failure = e->margin_failure();
    t.row_fail.push_back(failure && *failure < 0.0);
  }
  return t;
}

Table attachment_table(const sim::StructureResult& r, sim::UnitSystem units) {
  Table t;
  t.caption = "Attachment loads (seat axes)";
  t.header = {"Attachment", "Peak load", "At", "Fx", "Fy", "Fz", "Factor", "Allowable", "MS"};
  t.widths = {1.6, 0.8, 0.7, 0.7, 0.7, 0.7, 0.55, 0.8, 0.6};
  t.numeric = {false, true, true, true, true, true, true, true, true};
  for (const sim::AttachmentLoad& a : r.attachments) {
    const std::optional<double> m = a.margin();
    t.rows.push_back({{a.kind + " " + a.name},
                      {display_value(a.peak, "N", units)},
                      {ms(a.time)},
                      {display_value(a.force_S.x(), "N", units)},
                      {display_value(a.force_S.y(), "N", units)},
                      {display_value(a.force_S.z(), "N", units)},
                      {format_number(a.fitting_factor, 3)},
                      {optional_value(a.allowable, "N", units)},
                      {margin_text(m), margin_style(m)}});
    t.row_fail.push_back(m && *m < 0.0);
  }
  return t;
}

Table rupture_table(const sim::StructureResult& r, sim::UnitSystem units) {
  Table t;
  t.caption = "Ruptures (in the order the elements broke; each carries nothing from then on)";
  t.header = {"Element", "End", "Cause", "At", "Value", "Limit", "Load on the end", "Where"};
  t.widths = {0.8, 0.4, 0.6, 0.7, 0.85, 0.85, 0.9, 2.0};
  t.numeric = {true, false, false, true, true, true, true, false};
  for (const sim::RuptureEvent& e : r.ruptures) {
    t.rows.push_back({{std::to_string(e.element)},
                      {e.end},
                      {e.cause},
                      {ms(e.time)},
                      {display_value(e.value, e.unit, units), Style::Fail},
                      {display_value(e.limit, e.unit, units)},
                      {display_value(e.force_S.norm(), "N", units)},
                      {e.where}});
    t.row_fail.push_back(true);
  }
  return t;
}

Table permanent_set_table(const sim::StructureResult& r, sim::UnitSystem units) {
  Table t;
  t.caption = "Permanent set after springback (from t = 0, seat axes)";
  t.header = {"Point", "Node", "dx", "dy", "dz", "Judged", "Value", "Limit"};
  t.widths = {1.6, 0.5, 0.85, 0.85, 0.85, 0.8, 0.75, 0.75};
  t.numeric = {false, true, true, true, true, false, true, true};
  for (const sim::PermanentSet& p : r.permanent_set) {
    const bool over = p.limit && p.value > *p.limit;
    t.rows.push_back({{p.name},
                      {std::to_string(p.node)},
                      {display_value(p.displacement_S.x(), "m", units)},
                      {display_value(p.displacement_S.y(), "m", units)},
                      {display_value(p.displacement_S.z(), "m", units)},
                      {p.direction},
                      {display_value(p.value, "m", units), over ? Style::Fail : Style::Normal},
                      {optional_value(p.limit, "m", units)}});
    t.row_fail.push_back(over);
  }
  return t;
}

// The last snapshot's seat, each element coloured by its worst |σ| over the run as a percentage
// of its yield allowable (of the material curve's yield when no allowable is given).
std::optional<Figure> stress_ratio_figure(const sim::Recording& rec, sim::UnitSystem units) {
  if (rec.snapshots.empty() || rec.snapshots.back().beams.empty()) return std::nullopt;
  const DisplayUnit len = display_unit("m", units);
  ShapeSpec shape;
  shape.title = "Seat at t = " + ms(rec.snapshots.back().time) + ", coloured by peak |σ| / yield";
  shape.x_label = "x (forward) [" + len.label + "]";
  shape.y_label = "Height z [" + len.label + "]";
  shape.color_label = "Peak |σ| / yield [%]";
  auto ratio = [&](int element) {
    for (const sim::ElementMargin& e : rec.structure.elements)
      if (e.element == element && e.yield_for_warning) return 100.0 * std::abs(e.stress.value) / *e.yield_for_warning;
    return 0.0;
  };
  auto project = [&](const sim::SnapBeam& b, double value) {
    ShapeBeam sb{b.element, {}, value, b.is_absorber};
    for (const Eigen::Vector3d& p : b.centerline_W) sb.points.emplace_back(p.x() * len.scale, p.z() * len.scale);
    return sb;
  };
  // Only the last shape: the snapshots are in W, and the sled has moved since the first.
  for (const sim::SnapBeam& b : rec.snapshots.back().beams) {
    const double value = b.is_absorber ? 0.0 : ratio(b.element);
    shape.final.push_back(project(b, value));
    shape.color_max = std::max(shape.color_max, value);
  }
  shape.color_max = std::max(shape.color_max, 100.0);  // the scale always reaches yield
  Figure f{"seat_stress_ratio", "Seat (x–z side projection, world frame): each element coloured by its worst "
                                "|stress| over the run as a percentage of its yield (100 % = yield); dotted: energy "
                                "absorbers (an element without a known yield is drawn at 0 %)",
           shape};
  f.height = 300.0;
  return f;
}

}  // namespace

std::vector<std::string> grouped_warnings(const std::vector<sim::ModelWarning>& warnings) {
  std::vector<std::string> ids;
  for (const sim::ModelWarning& w : warnings)
    if (std::find(ids.begin(), ids.end(), w.id) == ids.end()) ids.push_back(w.id);
  std::vector<std::string> out;
  for (const std::string& id : ids) {
    std::vector<const sim::ModelWarning*> group;
    for (const sim::ModelWarning& w : warnings)
      if (w.id == id) group.push_back(&w);
    std::stable_sort(group.begin(), group.end(), [](auto* a, auto* b) { return a->ratio > b->ratio; });
    std::string text = "WARNING: " + group.front()->message;
    if (group.size() > 1) {
      constexpr size_t kNamed = 12;
      text += "; the same for " + std::to_string(group.size() - 1) + " more: ";
      for (size_t i = 1; i < group.size() && i <= kNamed; ++i)
        text += (i == 1 ? "" : ", ") + group[i]->where + " (" + format_number(group[i]->ratio, 3) + "×)";
      if (group.size() - 1 > kNamed) text += ", and others";
    }
    out.push_back(text + ".");
  }
  return out;
}

std::string margin_text(const std::optional<double>& ms) {
  if (!ms) return "—";
  if (std::isinf(*ms)) return "∞";
  return (*ms >= 0.0 ? "+" : "") + format_fixed(*ms, 2);
}

Section structure_section(const sim::Recording& rec, sim::UnitSystem units) {
  const sim::StructureResult& r = rec.structure;
  if (r.seat != sim::SeatStructure::FiniteElement && r.attachments.empty()) return {};
  Section s{"structure", "Structure", {}, true};
  s.blocks.push_back(Paragraph{"The seat's requirements and their verdicts open the report (Summary); below is "
                               "what they were judged from.", Style::Note});
  for (const std::string& w : grouped_warnings(rec.warnings)) s.blocks.push_back(Paragraph{w, Style::Fail});
  if (!r.ruptures.empty()) {
    s.blocks.push_back(Paragraph{"The seat broke: " + std::to_string(r.ruptures.size()) +
                                     (r.ruptures.size() == 1 ? " element reached its rupture law" : " elements reached their rupture laws") +
                                     " (strain at the elongation, stress at the ultimate, or a fitting's allowable load) and "
                                     "opened; the frames draw it dark with a gap at the broken end.",
                                 Style::Fail});
    s.blocks.push_back(rupture_table(r, units));
  }
  if (!r.elements.empty()) {
    s.blocks.push_back(Paragraph{"MS = allowable / |actual| − 1 at the worst section point over the run; ultimate "
                                 "strength and elongation at break decide failure, yield whether the member deforms "
                                 "permanently. \"—\": no allowable given (not assessed); \"∞\": the member carried nothing.",
                                 Style::Note});
    s.blocks.push_back(margin_table(r, units));
    if (std::optional<Figure> f = stress_ratio_figure(rec, units)) s.blocks.push_back(*f);
  }
  if (!r.permanent_set.empty()) {
    s.blocks.push_back(Paragraph{"After the run every load is taken off in steps with the supports held (springback); "
                                 "what stays is the permanent deformation, plastic set and absorber stroke.",
                                 Style::Note});
    s.blocks.push_back(permanent_set_table(r, units));
  } else if (!r.springback_failure.empty()) {
    s.blocks.push_back(Paragraph{"Springback not formed: " + r.springback_failure + ".", Style::Note});
  }
  if (!r.attachments.empty()) {
    s.blocks.push_back(Paragraph{"Peak load vector on each seat support (floor fitting) and belt anchor; MS = allowable / "
                                 "(fitting factor × peak) − 1.", Style::Note});
    s.blocks.push_back(attachment_table(r, units));
  }
  s.blocks.push_back(Paragraph{"Peaks are taken at every accepted step up to t = " + ms(r.assessed_until) +
                                   "; allowables come from the deck (materials: allowables; supports and anchors: "
                                   "allowable_load, fitting_factor). A check without its allowable is not assessed.",
                               Style::Note});
  return s;
}

}  // namespace report
