#include "sim/study/response_surface.h"

#include <Eigen/Dense>
#include <algorithm>

namespace sim::study {
namespace {

// The terms' values at coded factors c, in the order of ResponseSurface::terms.
std::vector<double> term_values(const std::vector<double>& c) {
  std::vector<double> t{1.0};
  for (double ci : c) t.push_back(ci);
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i; j < c.size(); ++j) t.push_back(c[i] * c[j]);
  return t;
}

std::vector<std::string> term_names(size_t factors) {
  std::vector<std::string> names{"1"};
  for (size_t i = 0; i < factors; ++i) names.push_back("c" + std::to_string(i));
  for (size_t i = 0; i < factors; ++i)
    for (size_t j = i; j < factors; ++j)
      names.push_back(i == j ? "c" + std::to_string(i) + "^2" : "c" + std::to_string(i) + "*c" + std::to_string(j));
  return names;
}

std::vector<double> coded(const ResponseSurface& s, const std::vector<double>& x) {
  std::vector<double> c;
  for (size_t i = 0; i < x.size(); ++i) c.push_back((x[i] - s.mid[i]) / s.half[i]);
  return c;
}

}  // namespace

double ResponseSurface::operator()(const std::vector<double>& x) const {
  const std::vector<double> t = term_values(coded(*this, x));
  double y = 0.0;
  for (size_t k = 0; k < t.size(); ++k) y += coefficients[k] * t[k];
  return y;
}

std::optional<ResponseSurface> fit_quadratic(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
  if (x.empty()) return std::nullopt;
  const size_t factors = x.front().size();
  ResponseSurface s;
  s.terms = term_names(factors);
  if (x.size() < s.terms.size()) return std::nullopt;
  for (size_t i = 0; i < factors; ++i) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end(), [i](const auto& a, const auto& b) { return a[i] < b[i]; });
    s.mid.push_back(0.5 * ((*lo)[i] + (*hi)[i]));
    s.half.push_back(0.5 * ((*hi)[i] - (*lo)[i]));
    if (!(s.half.back() > 0.0)) return std::nullopt;
  }
  Eigen::MatrixXd a(x.size(), s.terms.size());
  Eigen::VectorXd b(x.size());
  for (size_t p = 0; p < x.size(); ++p) {
    const std::vector<double> t = term_values(coded(s, x[p]));
    for (size_t k = 0; k < t.size(); ++k) a(p, k) = t[k];
    b(p) = y[p];
  }
  const Eigen::VectorXd beta = a.colPivHouseholderQr().solve(b);
  s.coefficients.assign(beta.data(), beta.data() + beta.size());
  const double ss_res = (a * beta - b).squaredNorm();
  const double ss_tot = (b.array() - b.mean()).square().sum();
  s.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
  return s;
}

}  // namespace sim::study
