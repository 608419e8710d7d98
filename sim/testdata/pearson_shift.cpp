#include "sim/testdata/pearson_shift.h"

#include <cmath>
#include <limits>
#include <vector>

namespace sim {

namespace {

std::vector<double> centred(std::span<const double> x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> out(x.begin(), x.end());
  for (double& v : out) v -= mean;
  return out;
}

// sums[k] = x[0] + ... + x[k-1], squares[k] likewise for x².
struct PrefixSums {
  std::vector<double> sums, squares;
  explicit PrefixSums(const std::vector<double>& x) : sums(x.size() + 1, 0.0), squares(x.size() + 1, 0.0) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      sums[k + 1] = sums[k] + x[k];
      squares[k + 1] = squares[k] + x[k] * x[k];
    }
  }
  double sum(std::size_t first, std::size_t end) const { return sums[end] - sums[first]; }
  double square_sum(std::size_t first, std::size_t end) const { return squares[end] - squares[first]; }
};

// Four partial sums: the additions of one chain wait on each other, four chains do not.
double dot(const double* x, const double* y, std::size_t n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += x[k] * y[k];
    s1 += x[k + 1] * y[k + 1];
    s2 += x[k + 2] * y[k + 2];
    s3 += x[k + 3] * y[k + 3];
  }
  for (; k < n; ++k) s0 += x[k] * y[k];
  return (s0 + s1) + (s2 + s3);
}

class Correlator {
 public:
  Correlator(std::span<const double> t, std::span<const double> c)
      : t_(centred(t)), c_(centred(c)), t_sums_(t_), c_sums_(c_), total_t_(t_sums_.square_sum(0, t_.size())),
        total_c_(c_sums_.square_sum(0, c_.size())) {}

  // Pearson correlation of t[t_first, t_first + n) with c[c_first, c_first + n); NaN when either
  // part is constant to rounding (no correlation can be formed).
  double operator()(std::size_t t_first, std::size_t c_first, std::size_t n) const {
    const double m = static_cast<double>(n);
    const double st = t_sums_.sum(t_first, t_first + n), sc = c_sums_.sum(c_first, c_first + n);
    const double var_t = t_sums_.square_sum(t_first, t_first + n) - st * st / m;
    const double var_c = c_sums_.square_sum(c_first, c_first + n) - sc * sc / m;
    if (!(var_t > kConstant * total_t_) || !(var_c > kConstant * total_c_)) return std::numeric_limits<double>::quiet_NaN();
    const double cov = dot(t_.data() + t_first, c_.data() + c_first, n) - st * sc / m;
    return cov / std::sqrt(var_t * var_c);
  }

 private:
  // A part whose variance is below this share of the whole curve's is constant but for the
  // rounding of the prefix sums (a few ulps of the total per sample).
  static constexpr double kConstant = 1e-12;
  std::vector<double> t_, c_;
  PrefixSums t_sums_, c_sums_;
  double total_t_, total_c_;
};

}  // namespace

long best_pearson_shift(std::span<const double> t, std::span<const double> c, std::size_t max_shift) {
  const std::size_t n = t.size();
  const Correlator correlation(t, c);
  double best = correlation(0, 0, n);
  if (std::isnan(best)) best = -std::numeric_limits<double>::infinity();
  long chosen = 0;
  for (std::size_t s = 1; s <= max_shift && s < n - 1; ++s) {
    const double left = correlation(0, s, n - s);  // C moved left: T's start against C's later part
    if (left > best) best = left, chosen = static_cast<long>(s);
    const double right = correlation(s, 0, n - s);
    if (right > best) best = right, chosen = -static_cast<long>(s);
  }
  return chosen;
}

}  // namespace sim
