#include "sim/study/statistics.h"

#include <algorithm>
#include <cmath>

namespace sim::study {

double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

Statistics statistics_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  Statistics s;
  s.n = values.size();
  for (double x : values) s.mean += x;
  s.mean /= static_cast<double>(s.n);
  double squares = 0.0;
  for (double x : values) squares += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(squares / static_cast<double>(s.n - 1)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  s.q05 = quantile(values, 0.05);
  s.q95 = quantile(values, 0.95);
  return s;
}

}  // namespace sim::study
