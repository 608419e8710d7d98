#include "report/plot_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/display_units.h"

namespace report {

double nice_step_at_least(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= x * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

Ticks nice_ticks(double data_min, double data_max, int target) {
  if (!std::isfinite(data_min) || !std::isfinite(data_max)) data_min = 0.0, data_max = 1.0;
  if (data_min > data_max) std::swap(data_min, data_max);
  if (data_max - data_min <= 1e-12 * std::max(std::abs(data_min), std::abs(data_max))) {
    const double pad = data_min == 0.0 ? 1.0 : 0.1 * std::abs(data_min);
    data_min -= pad;
    data_max += pad;
  }
  if (target < 2) target = 2;
  Ticks t;
  t.step = nice_step_at_least((data_max - data_min) / target);
  // Small tolerance so that a value a hair above a multiple of step does not add a whole tick.
  const double eps = 1e-9 * t.step;
  t.lo = std::floor((data_min + eps) / t.step) * t.step;
  t.hi = std::ceil((data_max - eps) / t.step) * t.step;
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  // Decimals: the fewest that write the step exactly (2.5 needs one, 0.25 two, 25 none).
  int decimals = 0;
  while (decimals < 12) {
    const double scaled = t.step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  // Steps below 1e-4 (a study's second moment of area, 6e-8 m^4) or values from a million up (a
  // modulus in Pa) would need long runs of digits: those ticks are written in exponent form.
  const bool exponent = t.step < 1e-4 || std::max(std::abs(t.lo), std::abs(t.hi)) >= 1e6;
  for (int i = 0; i <= n; ++i) {
    double v = t.lo + i * t.step;
    if (std::abs(v) < 0.5 * eps) v = 0.0;
    t.values.push_back(v);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    t.labels.push_back(exponent ? std::string(buffer) : format_fixed(v, decimals));
  }
  return t;
}

Ticks nice_ticks_holding(double data_min, double data_max, const std::vector<double>& levels, int target) {
  for (double v : levels) data_min = std::min(data_min, v), data_max = std::max(data_max, v);
  Ticks t = nice_ticks(data_min, data_max, target);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double eps = 1e-9 * t.step;
    bool widened = false;
    for (double v : levels) {
      if (std::abs(v - t.hi) <= eps) data_max = v + 0.5 * t.step, widened = true;
      if (std::abs(v - t.lo) <= eps) data_min = v - 0.5 * t.step, widened = true;
    }
    if (!widened) break;
    t = nice_ticks(data_min, data_max, target);
  }
  return t;
}

}  // namespace report
