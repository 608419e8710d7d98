#include "sim/testdata/sprague_geers.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sim {
namespace {

// x_i · sqrt(w_i): the trapezoidal integral ∫ x y dt becomes the dot product of two such vectors.
std::vector<double> weighted(std::span<const double> time, std::span<const double> x) {
  std::vector<double> v(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double left = i > 0 ? time[i] - time[i - 1] : 0.0;
    const double right = i + 1 < x.size() ? time[i + 1] - time[i] : 0.0;
    v[i] = x[i] * std::sqrt(0.5 * (left + right));
  }
  return v;
}

// Neumaier's compensated sum: the error of a long sum of squares stays at a rounding or two
// instead of growing with the number of terms, so that c = 1.3 m gives M = 0.3 to the last digits.
class Sum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    carry_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + carry_; }

 private:
  double sum_ = 0.0, carry_ = 0.0;
};

double norm(const std::vector<double>& v) {
  Sum s;
  for (double x : v) s.add(x * x);
  return std::sqrt(s.value());
}

// The angle between u and v, by Kahan's 2·atan2(|û − v̂|, |û + v̂|) rather than arccos of the
// cosine: arccos is ill-conditioned near 1 (a cosine of 1 − 1e-16 gives 1.5e-8 rad), so curves in
// phase would show a phase error of the size of the round-off's square root.
double angle(const std::vector<double>& u, double nu, const std::vector<double>& v, double nv) {
  Sum diff, sum;
  for (size_t i = 0; i < u.size(); ++i) {
    const double a = u[i] / nu, b = v[i] / nv;
    diff.add((a - b) * (a - b));
    sum.add((a + b) * (a + b));
  }
  return 2.0 * std::atan2(std::sqrt(diff.value()), std::sqrt(sum.value()));
}

}  // namespace

SpragueGeers sprague_geers(std::span<const double> time, std::span<const double> measured,
                           std::span<const double> computed) {
  if (time.size() != measured.size() || time.size() != computed.size())
    throw std::invalid_argument("Sprague-Geers: time, measured and computed differ in length");
  if (time.size() < 2) throw std::invalid_argument("Sprague-Geers: fewer than 2 points");
  for (size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1])) throw std::invalid_argument("Sprague-Geers: time does not increase");
  const std::vector<double> m = weighted(time, measured), c = weighted(time, computed);
  const double nm = norm(m), nc = norm(c);
  if (!(nm > 0.0)) throw std::invalid_argument("Sprague-Geers: the measured curve is zero everywhere");
  if (!(nc > 0.0)) throw std::invalid_argument("Sprague-Geers: the computed curve is zero everywhere");
  SpragueGeers r;
  r.magnitude = nc / nm - 1.0;  // sqrt(I_cc / I_mm)
  r.phase = angle(m, nm, c, nc) / std::numbers::pi;
  r.combined = std::hypot(r.magnitude, r.phase);
  return r;
}

}  // namespace sim
