// Tests sim/study/statistics.cpp and response_surface.cpp: quantiles as R's default, sample
// standard deviation, and a quadratic surface that recovers a quadratic exactly (R² = 1) even
// with factors twenty decades apart.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/study/response_surface.h"
#include "sim/study/statistics.h"

namespace sim::study {
namespace {

TEST(Statistics, MeanSdAndQuantilesAsRDefault) {
  const Statistics s = statistics_of({4, 1, 3, 2, 5});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.q05, 1.2);  // R: quantile(1:5, 0.05) = 1.2
  EXPECT_DOUBLE_EQ(s.q95, 4.8);
  EXPECT_EQ(statistics_of({7}).sd, 0.0);
  EXPECT_EQ(statistics_of({7}).q95, 7.0);
}

TEST(ResponseSurface, RecoversAQuadraticExactly) {
  const auto f = [](double a, double b) { return 3.0 + 2.0 * a * 1e-11 - 4.0 * b * 1e8 + 0.5 * a * b * 1e-3; };
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (double a : {1.9e11, 2.0e11, 2.1e11})
    for (double b : {5.7e-8, 6.0e-8, 6.3e-8}) x.push_back({a, b}), y.push_back(f(a, b));
  const auto fit = fit_quadratic(x, y);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->terms.size(), 6u);
  EXPECT_NEAR(fit->r2, 1.0, 1e-12);
  EXPECT_NEAR((*fit)({1.95e11, 6.1e-8}), f(1.95e11, 6.1e-8), 1e-9);
}

TEST(ResponseSurface, NeedsAsManyPointsAsTermsAndVaryingFactors) {
  EXPECT_FALSE(fit_quadratic({{1, 1}, {2, 2}, {3, 1}}, {1, 2, 3}).has_value());
  EXPECT_FALSE(fit_quadratic({{1}, {1}, {1}, {1}}, {1, 2, 3, 4}).has_value());
  const auto line = fit_quadratic({{0}, {1}, {2}, {3}}, {1, 3, 5, 7});
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->r2, 1.0, 1e-12);
}

}  // namespace
}  // namespace sim::study
