#include "report/cross_plot.h"

#include <algorithm>
#include <vector>

#include "report/build_common.h"
#include "report/display_units.h"
#include "sim/core/resample_linear.h"

namespace report {
namespace {

// The run's times that the test covers too.
std::vector<double> common_times(const std::vector<double>& run_time, const sim::TestOverlay& o) {
  std::vector<double> times;
  if (o.time.empty()) return times;
  for (double t : run_time)
    if (t >= o.time.front() && t <= o.time.back()) times.push_back(t);
  return times;
}

constexpr double kSide = 300.0;  // pt

}  // namespace

std::optional<Figure> cross_plot_figure(const sim::Recording& rec, const sim::TestOverlay& o, sim::UnitSystem units) {
  if (o.sim_values.size() != rec.time.size()) return std::nullopt;
  const std::vector<double> times = common_times(rec.time, o);
  if (times.size() < 2) return std::nullopt;
  const std::vector<double> test = sim::resample_linear(o.time, o.values, times);
  const DisplayUnit du = display_unit(o.unit, units);
  Series points;
  points.label = "simulation against test, " + ms(times.front()) + " to " + ms(times.back());
  points.color = palette(0);
  for (size_t k = 0, i = 0; k < rec.time.size() && i < times.size(); ++k) {
    if (rec.time[k] != times[i]) continue;
    points.x.push_back(test[i] * du.scale);
    points.y.push_back(o.sim_values[k] * du.scale);
    ++i;
  }
  const auto [xlo, xhi] = std::minmax_element(points.x.begin(), points.x.end());
  const auto [ylo, yhi] = std::minmax_element(points.y.begin(), points.y.end());
  const double lo = std::min(*xlo, *ylo), hi = std::max(*xhi, *yhi);
  Series equality{"line of equality (simulation = test)", {lo, hi}, {lo, hi}, {0.45, 0.45, 0.45}, Dash::Dashed, 1.0};
  const std::string quantity = channel_quantity(rec, o.sim_channel);
  const std::string filter = o.cfc ? filter_text(o.cfc) : "unfiltered";
  PlotSpec plot{"Cross plot: " + o.sim_channel, "Test " + o.test_channel + ": " + axis_label(quantity, o.unit, units),
                "Simulation: " + axis_label(quantity, o.unit, units), {std::move(points), std::move(equality)}, true};  // the line on top
  return Figure{"cross_" + slug(o.sim_channel + "_" + o.test_channel),
                "Cross plot of " + o.sim_channel + " against test " + o.test_channel + " (" + filter +
                    "): on the dashed line the simulation equals the test",
                plot, kSide + 60.0, kSide};  // near square: the line of equality near 45°
}

}  // namespace report
