// The comparison report (`seatsim compare OUT_A OUT_B`): run A solid against run B dashed, the
// criteria side by side with the change, and the run facts side by side.
#include <algorithm>
#include <map>

#include "report/build_common.h"
#include "report/build_report.h"
#include "report/comparison_test_section.h"
#include "sim/core/display_text.h"

namespace report {
namespace {

const sim::CriterionResult* find_criterion(const sim::Recording& rec, const sim::CriterionResult& c) {
  for (const sim::CriterionResult& d : rec.criteria)
    if (d.occupant == c.occupant && d.id == c.id) return &d;
  return nullptr;
}

Section facts_section(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels) {
  Section s{"manifest", "Runs compared", {}, false};
  Table t;
  t.caption = "What ran";
  t.header = {"Item", labels[0], labels[1]};
  t.widths = {1.0, 1.6, 1.6};
  t.numeric = {false, false, false};
  auto row = [&](std::string k, std::string va, std::string vb) {
    const bool differ = va != vb;
    t.rows.push_back({{std::move(k), Style::Strong}, {std::move(va), differ ? Style::Strong : Style::Normal}, {std::move(vb), differ ? Style::Strong : Style::Normal}});
    t.row_fail.push_back(false);
  };
  row("Title", sim::shorten_for_display(a.scene.title), sim::shorten_for_display(b.scene.title));
  row("Seat", sim::shorten_for_display(seat_description(a)), sim::shorten_for_display(seat_description(b)));
  row("Deck", a.facts.deck_path, b.facts.deck_path);
  row("Deck hash", a.facts.deck_hash, b.facts.deck_hash);
  row("Program version", a.facts.program_version, b.facts.program_version);
  row("End time", format_number(a.facts.t_end * 1e3, 4) + " ms", format_number(b.facts.t_end * 1e3, 4) + " ms");
  row("Steps", std::to_string(a.facts.steps), std::to_string(b.facts.steps));
  row("Energy balance error", format_fixed(a.facts.energy_error * 100, 3) + " %", format_fixed(b.facts.energy_error * 100, 3) + " %");
  row("Outcome", a.facts.diverged ? "diverged" : "completed", b.facts.diverged ? "diverged" : "completed");
  std::map<std::string, std::array<std::string, 2>> pulse;
  for (const auto& [k, v] : a.facts.pulse) pulse[k][0] = v;
  for (const auto& [k, v] : b.facts.pulse) pulse[k][1] = v;
  for (const auto& [k, v] : pulse) row("Pulse: " + k, v[0].empty() ? "—" : v[0], v[1].empty() ? "—" : v[1]);
  s.blocks.push_back(t);
  s.blocks.push_back(Paragraph{"Rows where the runs differ are set in bold.", Style::Note});
  return s;
}

Section criteria_compare_section(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                                 sim::UnitSystem units) {
  Section s{"criteria", "Criteria, " + labels[0] + " against " + labels[1], {}, true};
  Table t;
  t.caption = "Criteria of both runs (change = (A − B) / |B|)";
  t.header = {"Occupant", "Criterion", "Limit", labels[0], "Result", labels[1], "Result", "Change"};
  t.widths = {0.8, 1.6, 0.9, 0.9, 0.6, 0.9, 0.6, 0.7};
  t.numeric = {false, false, true, true, false, true, false, true};
  std::vector<const sim::CriterionResult*> rows;
  for (const sim::CriterionResult& c : a.criteria) rows.push_back(&c);
  for (const sim::CriterionResult& c : b.criteria)
    if (!find_criterion(a, c)) rows.push_back(&c);
  for (const sim::CriterionResult* c : rows) {
    const sim::CriterionResult* ca = find_criterion(a, *c);
    const sim::CriterionResult* cb = find_criterion(b, *c);
    auto value = [&](const sim::CriterionResult* x) { return x ? display_value(x->value, x->unit, units) : std::string("—"); };
    auto verdict = [&](const sim::CriterionResult* x) { return x ? verdict_cell(*x) : Cell{"—"}; };
    std::string change = "—";
    if (ca && cb && cb->value != 0.0) {
      const double d = (ca->value - cb->value) / std::abs(cb->value) * 100.0;
      change = (d > 0 ? "+" : "") + format_fixed(d, 1) + " %";
    }
    t.rows.push_back({{c->occupant.empty() ? "seat" : c->occupant}, {c->label, Style::Strong},
                      {c->limit ? display_value(*c->limit, c->unit, units) : "—"}, {value(ca)}, verdict(ca), {value(cb)},
                      verdict(cb), {change}});
    t.row_fail.push_back((ca && !ca->pass()) || (cb && !cb->pass()));
  }
  if (t.rows.empty()) s.blocks.push_back(Paragraph{"Neither run has criteria.", Style::Note});
  else s.blocks.push_back(t);
  return s;
}

Section overlay_section(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                        sim::UnitSystem units) {
  Section s{"time_histories", "Time histories, " + labels[0] + " (solid) against " + labels[1] + " (dashed)", {}, true};
  const std::vector<Panel> pa = collect_panels(a);
  const std::vector<Panel> pb = collect_panels(b);
  for (const Panel& p : pa) {
    const auto qb = std::find_if(pb.begin(), pb.end(), [&](const Panel& q) { return q.id == p.id; });
    PlotSpec plot{p.title, "Time [ms]", axis_label(p.quantity, p.curves.front().unit, units), {}, true};
    int color = 0;
    for (const Curve& c : p.curves) {
      const Rgb rgb = palette(color++);
      plot.series.push_back(to_series(c, units, rgb, Dash::Solid, labels[0] + ": " + c.name));
      if (qb == pb.end()) continue;
      for (const Curve& d : qb->curves)
        if (d.name == c.name) plot.series.push_back(to_series(d, units, rgb, Dash::Dashed, labels[1] + ": " + d.name));
    }
    s.blocks.push_back(Figure{p.id, p.title + ": " + labels[0] + " solid, " + labels[1] + " dashed", plot});
  }
  if (pa.empty()) s.blocks.push_back(Paragraph{"No channels match the report's naming convention.", Style::Note});
  return s;
}

}  // namespace

Document build_comparison_document(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                                   const ReportOptions& opt) {
  const sim::UnitSystem units = opt.display_units.value_or(a.scene.deck_units);
  Document d;
  // Shown on every page: cut to kMaxShownTitleChars (each run's summary.json keeps the whole text).
  d.title = sim::shorten_for_display(opt.title.empty() ? "Comparison: " + labels[0] + " against " + labels[1] : opt.title);
  d.subtitle = sim::shorten_for_display(a.scene.title == b.scene.title ? a.scene.title
                                                                       : sim::shorten_for_display(a.scene.title, 100) + " / " +
                                                                             sim::shorten_for_display(b.scene.title, 100));
  d.program = "seatsim " + a.facts.program_version;
  d.deck_hash = a.facts.deck_hash.substr(0, 12) + " / " + b.facts.deck_hash.substr(0, 12);
  const CriteriaCounts na = count_criteria(a), nb = count_criteria(b);
  d.pass = na.failed == 0 && nb.failed == 0 && !a.facts.diverged && !b.facts.diverged;
  d.verdict = "COMPARISON";
  Section summary{"summary", "Summary", {}, false};
  for (int r = 0; r < 2; ++r) {
    const sim::Recording& rec = r == 0 ? a : b;
    const CriteriaCounts& n = r == 0 ? na : nb;
    const bool ok = n.failed == 0 && !rec.facts.diverged;
    summary.blocks.push_back(Paragraph{labels[r] + ": " + (rec.facts.diverged ? "DIVERGED" : ok ? "PASS" : "FAIL") + ", " +
                                           std::to_string(n.failed) + " of " + std::to_string(n.passed + n.failed) + " criteria with a limit not met.",
                                       ok ? Style::Pass : Style::Fail});
  }
  d.sections.push_back(summary);
  d.sections.push_back(facts_section(a, b, labels));
  Section pulse{"pulse", "Crash pulse", {}, true};
  for (Figure& f : pulse_figures({&a, &b}, {labels[0], labels[1]}, units, opt.minimum_pulse)) pulse.blocks.push_back(std::move(f));
  if (!pulse.blocks.empty()) d.sections.push_back(pulse);
  d.sections.push_back(criteria_compare_section(a, b, labels, units));
  d.sections.push_back(overlay_section(a, b, labels, units));
  Section test = comparison_test_section(a, b, labels, units);
  if (!test.blocks.empty()) d.sections.push_back(std::move(test));
  return d;
}

}  // namespace report
