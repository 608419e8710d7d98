#include "sim/testdata/overlay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

std::vector<double> uniform_grid(double t_start, double t_end, double sample_interval) {
  if (!(sample_interval > 0.0)) throw std::invalid_argument("uniform_grid: sample interval must be positive");
  if (!(t_end >= t_start)) return {};
  // 1e-9 of a step: an end that is a whole number of steps is kept despite round-off.
  const size_t n = static_cast<size_t>(std::floor((t_end - t_start) / sample_interval + 1e-9)) + 1;
  std::vector<double> g(n);
  for (size_t k = 0; k < n; ++k) g[k] = t_start + static_cast<double>(k) * sample_interval;
  return g;
}

std::vector<double> filtered_values(const TestSignal& signal, Cfc cfc) {
  if (signal.recorded_cfc && *signal.recorded_cfc <= static_cast<int>(cfc)) return signal.values;
  return cfc_filter(signal.values, uniform_sample_interval(signal.time), cfc);
}

TestOverlay make_overlay(const TestSignal& signal, const std::string& sim_channel, std::span<const double> grid,
                         std::optional<Cfc> cfc) {
  TestOverlay o;
  o.sim_channel = sim_channel;
  o.test_channel = signal.name;
  o.source = signal.source;
  o.unit = signal.unit;
  if (signal.time.empty()) return o;
  const std::vector<double> values = cfc ? filtered_values(signal, *cfc) : signal.values;
  for (double t : grid)
    if (t >= signal.time.front() && t <= signal.time.back()) o.time.push_back(t);
  o.values = resample_linear(signal.time, values, o.time);
  return o;
}

}  // namespace sim
