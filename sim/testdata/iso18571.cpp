#include "sim/testdata/iso18571.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/testdata/banded_dtw.h"
#include "sim/testdata/overlay.h"
#include "sim/testdata/pearson_shift.h"

namespace sim {

namespace {

using Curve = std::span<const double>;

// ((max − ε)/max)^k clipped to [0, 1]; 1 at ε ≤ 0.
double score(double error, double max_error, double k) {
  if (error <= 0.0) return 1.0;
  if (error >= max_error) return 0.0;
  return std::pow((max_error - error) / max_error, k);
}

double corridor_score(Curve t, Curve c, const Iso18571Options& o) {
  double t_norm = 0.0;
  for (double v : t) t_norm = std::max(t_norm, std::abs(v));
  const double inner = o.a0 * t_norm, outer = o.b0 * t_norm;
  double sum = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double d = std::abs(c[k] - t[k]);
    sum += d < inner ? 1.0 : d > outer ? 0.0 : std::pow((outer - d) / (outer - inner), o.k_corridor);
  }
  return sum / static_cast<double>(t.size());
}

struct Shift {
  long samples = 0;  // > 0: C moved left (it lagged T), < 0: moved right
  std::vector<double> t, c;  // the overlapping parts
};

Shift best_shift(Curve t, Curve c, const Iso18571Options& o) {
  const size_t max_shift = static_cast<size_t>(std::floor(static_cast<double>(t.size()) * o.max_shift));
  Shift r;
  r.samples = best_pearson_shift(t, c, max_shift);
  const auto s = static_cast<std::ptrdiff_t>(std::labs(r.samples));
  if (r.samples >= 0) {
    r.t.assign(t.begin(), t.end() - s);
    r.c.assign(c.begin() + s, c.end());
  } else {
    r.t.assign(t.begin() + s, t.end());
    r.c.assign(c.begin(), c.end() - s);
  }
  return r;
}

// Central differences (one-sided at the ends), then the 9-point moving average with 1, 3, 5, 7
// points towards the ends.
std::vector<double> smoothed_slope(const std::vector<double>& x, double dt) {
  const size_t n = x.size();
  std::vector<double> g(n), out(n);
  g[0] = (x[1] - x[0]) / dt;
  g[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (size_t k = 1; k + 1 < n; ++k) g[k] = (x[k + 1] - x[k - 1]) / (2.0 * dt);
  auto mean = [&](size_t first, size_t count) {
    double s = 0.0;
    for (size_t k = first; k < first + count; ++k) s += g[k];
    return s / static_cast<double>(count);
  };
  for (size_t k = 4; k + 4 < n; ++k) out[k] = mean(k - 4, 9);
  for (size_t idx = 0; idx < 4; ++idx) {
    const size_t count = 2 * idx + 1;
    out[idx] = mean(0, count);
    out[n - 1 - idx] = mean(n - count, count);
  }
  return out;
}

// The power of two that brings max(|a|, |b|) into [0.5, 1): multiplying by it is exact (no
// rounding) for every value of a normal record, so the rating is bit-identical, and no sum of
// squares of the scaled curves can overflow. 1 when both are zero.
double power_of_two_scale(Curve a, Curve b) {
  double peak = 0.0;
  for (Curve x : {a, b})
    for (double v : x) peak = std::max(peak, std::abs(v));
  if (peak == 0.0) return 1.0;
  int exponent = 0;
  std::frexp(peak, &exponent);  // peak = f·2^exponent, f in [0.5, 1)
  return std::ldexp(1.0, -exponent);
}

std::vector<double> scaled(Curve x, double factor) {
  std::vector<double> out(x.begin(), x.end());
  for (double& v : out) v *= factor;
  return out;
}

void require_finite(Curve x, const char* which) {
  for (size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k]))
      throw std::invalid_argument(std::string("iso18571: ") + which + " value " + std::to_string(k + 1) + " is not finite");
}

}  // namespace

std::string iso18571_grade(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.80) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

CorrelationRating iso18571_rating_uniform(std::span<const double> reference, std::span<const double> comparison,
                                          double dt, const Iso18571Options& o) {
  if (reference.size() != comparison.size())
    throw std::invalid_argument("iso18571: curves differ in length on the common grid");
  if (reference.size() < 10) throw Iso18571NotRated("fewer than 10 common samples");
  if (!(dt > 0.0)) throw std::invalid_argument("iso18571: sample interval must be positive");
  if (std::abs(o.w_corridor + o.w_phase + o.w_magnitude + o.w_slope - 1.0) > 1e-12)
    throw std::invalid_argument("iso18571: weights must sum to 1");
  require_finite(reference, "reference");
  require_finite(comparison, "comparison");
  if (std::all_of(reference.begin(), reference.end(), [](double v) { return v == 0.0; }))
    throw Iso18571NotRated("the reference curve is zero everywhere");
  // Exact rescaling (power_of_two_scale): the same rating, no overflow, no underflow of a0·max|T|.
  const double scale = power_of_two_scale(reference, comparison);
  const std::vector<double> t_scaled = scaled(reference, scale), c_scaled = scaled(comparison, scale);
  const Curve t = t_scaled, c = c_scaled;
  CorrelationRating r;
  r.corridor = corridor_score(t, c, o);
  const Shift s = best_shift(t, c, o);
  const double threshold = static_cast<double>(t.size()) * o.max_shift;
  r.phase = s.samples == 0 ? 1.0 : score(static_cast<double>(std::labs(s.samples)), threshold, o.k_phase);
  r.magnitude = score(warped_magnitude_error(s.c, s.t, o.dtw_band), o.max_magnitude_error, o.k_magnitude);
  const std::vector<double> dc = smoothed_slope(s.c, dt), dt_ref = smoothed_slope(s.t, dt);
  double num = 0.0, den = 0.0;
  for (size_t k = 0; k < dc.size(); ++k) {
    num += std::abs(dc[k] - dt_ref[k]);
    den += std::abs(dt_ref[k]);
  }
  const double slope_error = den > 0.0 ? num / den : (num > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
  r.slope = score(slope_error, o.max_slope_error, o.k_slope);
  r.overall = o.w_corridor * r.corridor + o.w_phase * r.phase + o.w_magnitude * r.magnitude + o.w_slope * r.slope;
  // Last line of defence: a sub-score that is not a number is a rating that cannot be formed.
  const std::pair<const char*, double> parts[] = {
      {"Z", r.corridor}, {"E_P", r.phase}, {"E_M", r.magnitude}, {"E_S", r.slope}, {"R", r.overall}};
  for (const auto& [name, value] : parts)
    if (!std::isfinite(value)) throw Iso18571NotRated(std::string(name) + " is not a finite number");
  r.grade = iso18571_grade(r.overall);
  // Provenance: the grid as given (from 0 here; iso18571_rating places it) and the shift bound
  // the phase search used (the same floor as phase_shift's).
  r.t_start = 0.0;
  r.t_end = static_cast<double>(t.size() - 1) * dt;
  r.step = dt;
  r.max_shift = std::floor(static_cast<double>(t.size()) * o.max_shift) * dt;
  return r;
}

CorrelationRating iso18571_rating(std::span<const double> reference_time, std::span<const double> reference,
                                  std::span<const double> comparison_time, std::span<const double> comparison,
                                  const Iso18571Options& o) {
  if (reference_time.size() != reference.size() || comparison_time.size() != comparison.size())
    throw std::invalid_argument("iso18571: time and values differ in length");
  if (reference.size() < 2 || comparison.size() < 2) throw Iso18571NotRated("curve too short");
  require_finite(reference_time, "reference time");
  require_finite(comparison_time, "comparison time");
  require_finite(reference, "reference");
  require_finite(comparison, "comparison");
  double t0 = std::max(reference_time.front(), comparison_time.front());
  double t1 = std::min(reference_time.back(), comparison_time.back());
  if (o.t_start) t0 = std::max(t0, *o.t_start);
  if (o.t_end) t1 = std::min(t1, *o.t_end);
  double dt = o.sample_interval.value_or((reference_time.back() - reference_time.front()) /
                                         static_cast<double>(reference_time.size() - 1));
  if (!(dt > 0.0)) throw std::invalid_argument("iso18571: sample interval must be positive");
  // At most kIso18571MaxPoints over [t0, t1]: a longer record is rated on the coarser step.
  const double span = t1 - t0;
  if (span > 0.0 && span / dt + 1.0 > static_cast<double>(kIso18571MaxPoints))
    dt = span / static_cast<double>(kIso18571MaxPoints - 1);
  const std::vector<double> grid = uniform_grid(t0, t1, dt);
  if (grid.size() < 10) throw Iso18571NotRated("the curves share fewer than 10 samples");
  // Scaled before resampling so the interpolation cannot overflow either (exact, see above);
  // iso18571_rating_uniform's own scaling is then by 1.
  const double scale = power_of_two_scale(reference, comparison);
  const std::vector<double> t = resample_linear(reference_time, scaled(reference, scale), grid);
  const std::vector<double> c = resample_linear(comparison_time, scaled(comparison, scale), grid);
  CorrelationRating r = iso18571_rating_uniform(t, c, dt, o);
  r.t_start = grid.front();
  r.t_end = grid.back();
  return r;
}

}  // namespace sim
