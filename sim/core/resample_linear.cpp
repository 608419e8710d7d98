#include "sim/core/resample_linear.h"

#include <algorithm>
#include <stdexcept>

namespace sim {

std::vector<double> resample_linear(std::span<const double> time, std::span<const double> values,
                                    std::span<const double> grid) {
  if (time.size() != values.size()) throw std::invalid_argument("resample_linear: time and values differ in length");
  if (time.empty()) throw std::invalid_argument("resample_linear: empty record");
  std::vector<double> out;
  out.reserve(grid.size());
  for (double t : grid) {
    if (t <= time.front()) { out.push_back(values.front()); continue; }
    if (t >= time.back()) { out.push_back(values.back()); continue; }
    const size_t k = static_cast<size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
    const double h = time[k + 1] - time[k];
    out.push_back(h > 0.0 ? values[k] + (values[k + 1] - values[k]) * (t - time[k]) / h : values[k + 1]);
  }
  return out;
}

}  // namespace sim
