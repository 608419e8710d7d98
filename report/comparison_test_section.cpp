#include "report/comparison_test_section.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "report/build_common.h"
#include "report/display_units.h"
#include "report/test_comparison_section.h"

namespace report {
namespace {

const sim::TestOverlay* overlay_of(const sim::Recording& rec, const sim::TestOverlay& like) {
  for (const sim::TestOverlay& o : rec.test_data)
    if (o.sim_channel == like.sim_channel && o.test_channel == like.test_channel) return &o;
  return nullptr;
}

// The overlays of both runs, each (test channel, simulated channel) pair once, A's order first.
std::vector<const sim::TestOverlay*> compared_pairs(const sim::Recording& a, const sim::Recording& b) {
  std::vector<const sim::TestOverlay*> pairs;
  for (const sim::TestOverlay& o : a.test_data) pairs.push_back(&o);
  for (const sim::TestOverlay& o : b.test_data)
    if (!overlay_of(a, o)) pairs.push_back(&o);
  return pairs;
}

std::optional<double> rating_of(const sim::TestOverlay* o) {
  if (!o || !o->rating) return std::nullopt;
  return o->rating->overall;
}

Cell rating_cell(const sim::TestOverlay* o) {
  if (!o) return {"—"};
  if (!o->rating) return {"not rated", Style::Note};
  return {format_fixed(o->rating->overall, 3) + " " + o->rating->grade, grade_style(o->rating->grade)};
}

Cell verdict_of(const sim::TestOverlay* o) {
  if (!o) return {"—"};
  return {o->verdict == "fail" ? "FAIL" : o->verdict, verdict_style(o->verdict)};
}

// Which run the test supports better on this channel, by R (higher is closer), ties within 0.005
// (the third decimal the table shows, rounded) called even.
std::string closer_run(const sim::TestOverlay* a, const sim::TestOverlay* b, const std::array<std::string, 2>& labels) {
  const std::optional<double> ra = rating_of(a), rb = rating_of(b);
  if (!ra || !rb) return "—";
  if (std::abs(*ra - *rb) < 0.005) return "even";
  return *ra > *rb ? labels[0] : labels[1];
}

Table ratings_table(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels) {
  Table t;
  t.caption = "ISO/TS 18571 R (grade) and validation verdict of each run against the test";
  t.header = {"Simulation channel", "Test channel", "Filter", labels[0] + ": R", "Verdict", labels[1] + ": R", "Verdict", "Closer"};
  t.widths = {1.8, 1.75, 0.75, 1.0, 0.7, 1.0, 0.7, 0.9};
  t.numeric = {false, false, false, true, false, true, false, false};
  for (const sim::TestOverlay* pair : compared_pairs(a, b)) {
    const sim::TestOverlay* oa = overlay_of(a, *pair);
    const sim::TestOverlay* ob = overlay_of(b, *pair);
    t.rows.push_back({{pair->sim_channel}, {pair->test_channel}, {pair->cfc ? filter_text(pair->cfc) : "unfiltered"},
                      rating_cell(oa), verdict_of(oa), rating_cell(ob), verdict_of(ob),
                      {closer_run(oa, ob, labels), Style::Strong}});
    t.row_fail.push_back((oa && oa->verdict == "fail") || (ob && ob->verdict == "fail"));
  }
  return t;
}

// The simulated curve as it was rated (at the comparison's class) on the run's time base.
std::optional<Curve> rated_curve(const sim::Recording& rec, const sim::TestOverlay* o) {
  if (!o || o->sim_values.size() != rec.time.size()) return std::nullopt;
  return Curve{o->sim_channel, o->unit, rec.time, o->sim_values};
}

Figure pair_figure(const sim::Recording& a, const sim::Recording& b, const sim::TestOverlay& pair,
                   const std::array<std::string, 2>& labels, sim::UnitSystem units) {
  PlotSpec plot{pair.sim_channel, "Time [ms]", axis_label(channel_quantity(a, pair.sim_channel), pair.unit, units), {}, true};
  Series test = to_series({pair.test_channel, pair.unit, pair.time, pair.values}, units, {0.1, 0.1, 0.1}, Dash::Dotted,
                          "test " + pair.test_channel);
  test.width = 1.6;
  plot.series.push_back(std::move(test));
  const sim::Recording* runs[] = {&a, &b};
  for (int r = 0; r < 2; ++r) {
    const sim::TestOverlay* o = overlay_of(*runs[r], pair);
    if (const std::optional<Curve> c = rated_curve(*runs[r], o))
      plot.series.push_back(to_series(*c, units, palette(r), r == 0 ? Dash::Solid : Dash::Dashed,
                                      labels[static_cast<size_t>(r)] + ": " + pair.sim_channel +
                                          (o->rating ? " (R = " + format_fixed(o->rating->overall, 3) + ")" : "")));
  }
  const std::string filter = pair.cfc ? filter_text(pair.cfc) : "unfiltered";
  return Figure{"test_" + slug(pair.sim_channel + "_" + pair.test_channel),
                pair.sim_channel + " against test " + pair.test_channel + " (" + filter + "): " + labels[0] + " solid, " +
                    labels[1] + " dashed, test dotted",
                plot};
}

}  // namespace

Section comparison_test_section(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                                sim::UnitSystem units) {
  Section s{"test_comparison", "Test comparison, " + labels[0] + " and " + labels[1] + " against the test", {}, true};
  const std::vector<const sim::TestOverlay*> pairs = compared_pairs(a, b);
  if (pairs.empty()) return s;
  s.blocks.push_back(Paragraph{"Each run rated against the same test channels, both curves filtered at the class in the "
                                   "Filter column. Closer: the run with the higher ISO/TS 18571 R (even within 0.005). Each run's "
                                   "own report (`seatsim report OUT --test FILE`) gives its Sprague–Geers, peak and corridor figures.",
                               Style::Note});
  s.blocks.push_back(ratings_table(a, b, labels));
  for (const sim::TestOverlay* pair : pairs) s.blocks.push_back(pair_figure(a, b, *pair, labels, units));
  return s;
}

}  // namespace report
