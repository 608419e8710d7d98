#include "report/plot_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace report {
namespace {

// Values on a decimal grid of 10^(floor(log10 span) - 4) of the axis' span (- 5 for time): finer
// than any screen, and the same text whether the report is written by `run` or rebuilt from the
// stored channels by `report OUT`. Those differ in the 10th digit, and rounding relative to each
// value (%.6g) would show the difference whenever a value sits on one of its many boundaries.
struct Grid {
  int decimals = 0;  // digits after the point
  static Grid of(double span, int steps_log10) {
    const int e = span > 0.0 && std::isfinite(span) ? static_cast<int>(std::floor(std::log10(span))) : 0;
    return {std::clamp(steps_log10 - e, 0, 15)};
  }
  nlohmann::json operator()(double v) const {
    if (!std::isfinite(v)) return nullptr;  // a gap in the curve
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return std::strtod(text, nullptr);
  }
};

// The span of the finite values of every series' member `values`.
template <typename Member>
double span(const std::vector<Series>& series, Member values) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : series)
    for (double v : s.*values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  return hi > lo ? hi - lo : std::abs(hi);
}

std::string hex(const Rgb& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

const char* dash_name(Dash d) { return d == Dash::Dashed ? "dashed" : d == Dash::Dotted ? "dotted" : "solid"; }

const char* role_name(SeriesRole r) {
  return r == SeriesRole::Test ? "test" : r == SeriesRole::Reference ? "reference" : "simulation";
}

// Seconds per unit of a "Time [unit]" label; 0 when the label is not a time in ms or s.
double seconds_per_unit(const std::string& x_label) {
  if (x_label == "Time [ms]") return 1e-3;
  if (x_label == "Time [s]") return 1.0;
  return 0.0;
}

nlohmann::json series_json(const Series& s, const Grid& gx, const Grid& gy) {
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
  for (double v : s.x) x.push_back(gx(v));
  for (double v : s.y) y.push_back(gy(v));
  return {{"label", s.label}, {"color", hex(s.color)}, {"dash", dash_name(s.dash)}, {"role", role_name(s.role)},
          {"filled", s.filled}, {"x", x}, {"y", y}};
}

}  // namespace

std::optional<nlohmann::json> plot_json(const Figure& f) {
  const auto* p = std::get_if<PlotSpec>(&f.body);
  if (!p || p->series.empty()) return std::nullopt;
  const double to_s = seconds_per_unit(p->x_label);
  if (to_s == 0.0) return std::nullopt;
  nlohmann::json series = nlohmann::json::array();
  const Grid gx = Grid::of(span(p->series, &Series::x), 5), gy = Grid::of(span(p->series, &Series::y), 4);
  for (const Series& s : p->series) series.push_back(series_json(s, gx, gy));
  return nlohmann::json{{"figure", "fig-" + f.id}, {"title", p->title},  {"x_label", p->x_label},
                        {"y_label", p->y_label},   {"x_unit", to_s == 1.0 ? "s" : "ms"}, {"x_to_s", to_s},
                        {"include_zero", p->include_zero}, {"series", series}};
}

}  // namespace report
