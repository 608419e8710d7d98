#include "sim/study/main_effects.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace sim::study {
namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double sd_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
}

// Factor j: the responses of the points at each of its labels, labels in order of appearance.
LevelEffect effect_of(const std::vector<std::vector<std::string>>& labels, const std::vector<std::optional<double>>& y,
                      size_t j, double grand_mean) {
  LevelEffect e;
  std::vector<std::vector<double>> at;
  for (size_t i = 0; i < y.size(); ++i) {
    if (!y[i]) continue;
    const auto it = std::find(e.levels.begin(), e.levels.end(), labels[i][j]);
    const size_t k = static_cast<size_t>(it - e.levels.begin());
    if (it == e.levels.end()) e.levels.push_back(labels[i][j]), at.emplace_back();
    at[k].push_back(*y[i]);
  }
  std::vector<double> means;
  for (const std::vector<double>& v : at) means.push_back(mean_of(v)), e.effects.push_back(means.back() - grand_mean);
  if (!means.empty()) e.sensitivity = *std::max_element(means.begin(), means.end()) - *std::min_element(means.begin(), means.end());
  return e;
}

}  // namespace

std::vector<LevelEffect> level_effects(const std::vector<std::vector<std::string>>& labels,
                                       const std::vector<std::optional<double>>& y) {
  std::vector<double> known;
  for (const auto& v : y)
    if (v) known.push_back(*v);
  const size_t factors = labels.empty() ? 0 : labels.front().size();
  std::vector<LevelEffect> out;
  if (known.empty()) return std::vector<LevelEffect>(factors);
  const double grand_mean = mean_of(known);
  for (size_t j = 0; j < factors; ++j) out.push_back(effect_of(labels, y, j, grand_mean));
  return out;
}

std::optional<std::vector<double>> standardised_coefficients(const std::vector<std::vector<double>>& x,
                                                             const std::vector<double>& y) {
  const size_t n = y.size(), k = x.empty() ? 0 : x.front().size();
  if (n <= k + 1 || sd_of(y) == 0.0) return std::nullopt;
  // Standardised columns: the coefficients of the fit are then the SRCs directly, and factors of
  // very different magnitudes (a modulus beside a length) do not make the solve ill-conditioned.
  Eigen::MatrixXd a(n, k + 1);
  std::vector<double> sd(k);
  for (size_t j = 0; j < k; ++j) {
    std::vector<double> column;
    for (size_t i = 0; i < n; ++i) column.push_back(x[i][j]);
    const double m = mean_of(column);
    sd[j] = sd_of(column);
    if (sd[j] == 0.0) return std::nullopt;
    for (size_t i = 0; i < n; ++i) a(i, j + 1) = (column[i] - m) / sd[j];
  }
  a.col(0).setOnes();
  const double my = mean_of(y), sy = sd_of(y);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) b(i) = (y[i] - my) / sy;
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data() + 1, c.data() + 1 + k);
}

}  // namespace sim::study
