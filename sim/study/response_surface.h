#pragma once
// A full quadratic response surface y ≈ b0 + Σ bi·ci + Σ bij·ci·cj (i ≤ j), fitted by least
// squares (Eigen, column-pivoting QR) in coded factors ci = (xi − mid_i)/half_i, which span
// [−1, 1] over the points: the raw values (a Young's modulus of 1e11 beside a length of 0.01)
// would make the normal matrix singular in double precision.
#include <optional>
#include <string>
#include <vector>

namespace sim::study {

struct ResponseSurface {
  std::vector<double> mid, half;     // coding of each factor
  std::vector<std::string> terms;    // "1", "c0", "c0*c1", "c1^2", ... (ci: factor i coded)
  std::vector<double> coefficients;  // one per term
  double r2 = 0.0;                   // 1 − SSres/SStot (1 when the response is constant and met)

  double operator()(const std::vector<double>& x) const;
};

// x: one row per point, one value per factor. nullopt when there are fewer points than terms or a
// factor does not vary.
std::optional<ResponseSurface> fit_quadratic(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

}  // namespace sim::study
