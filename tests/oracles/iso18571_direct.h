#pragma once
// The direct forms of two parts of ISO/TS 18571 (an oracle for tests/testdata/iso18571_parts_test.cpp):
// the phase search with a two-pass Pearson correlation per trial shift, and dynamic time warping
// over the whole cost matrix with a backtrack, as the standard describes them. O(N·shift·5) and
// O(N²) memory: for short curves only.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace oracles {

inline double pearson_two_pass(std::span<const double> x, std::span<const double> y) {
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= n, my /= n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return sxy / std::sqrt(sxx * syy);
}

// The shift (> 0: C moved left) of largest correlation; left before right, ties keep the smaller.
inline long best_shift_direct(std::span<const double> t, std::span<const double> c, std::size_t max_shift) {
  const std::size_t n = t.size();
  double best = pearson_two_pass(t, c);
  if (std::isnan(best)) best = -std::numeric_limits<double>::infinity();
  long chosen = 0;
  for (std::size_t s = 1; s <= max_shift && s < n - 1; ++s) {
    const double left = pearson_two_pass(t.subspan(0, n - s), c.subspan(s));
    if (left > best) best = left, chosen = static_cast<long>(s);
    const double right = pearson_two_pass(t.subspan(s), c.subspan(0, n - s));
    if (right > best) best = right, chosen = -static_cast<long>(s);
  }
  return chosen;
}

// ε_M over the full matrix: cells outside the band |i − j| ≤ radius cost +inf; the backtrack
// prefers (i−1, j), then (i, j−1), then (i−1, j−1) among equal costs.
inline double warped_magnitude_error_direct(const std::vector<double>& c, const std::vector<double>& t, double band) {
  const long n = static_cast<long>(c.size());
  const long radius = std::max<long>(0, static_cast<long>(std::ceil(band * static_cast<double>(n))) - 1);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> D(static_cast<std::size_t>(n * n), inf);
  auto at = [&](long i, long j) -> double& { return D[static_cast<std::size_t>(i * n + j)]; };
  auto cell = [&](long i, long j) { return (i < 0 || j < 0) ? inf : at(i, j); };
  for (long i = 0; i < n; ++i)
    for (long j = std::max(0L, i - radius); j <= std::min(n - 1, i + radius); ++j) {
      const double d = c[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(j)];
      const double before = (i == 0 && j == 0) ? 0.0 : std::min({cell(i - 1, j), cell(i, j - 1), cell(i - 1, j - 1)});
      at(i, j) = d * d + before;
    }
  double num = 0.0, den = 0.0;
  long i = n - 1, j = n - 1;
  while (true) {
    num += std::abs(c[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(j)]);
    den += std::abs(t[static_cast<std::size_t>(j)]);
    if (i == 0 && j == 0) break;
    const double up = cell(i - 1, j), left = cell(i, j - 1), diagonal = cell(i - 1, j - 1);
    if (up <= left && up <= diagonal) --i;
    else if (left <= diagonal) --j;
    else --i, --j;
  }
  if (den == 0.0) return num == 0.0 ? 0.0 : inf;
  return num / den;
}

}  // namespace oracles
