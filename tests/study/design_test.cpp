// Tests sim/study/design.cpp and seeded_random.h: the size and order of each design, Latin
// hypercube stratification, the central composite's 2^k + 2k + 1 points, and random designs that
// depend on their seed only (and the same on every standard library).
#include "sim/study/design.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace sim::study {
namespace {

TEST(SeededRandom, IsTheStandardMersenneTwisterWithOwnTransforms) {
  SeededRandom r(5489);  // std::mt19937_64's default seed: its first output is fixed by the standard
  EXPECT_EQ(r.uniform(), static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
  SeededRandom a(7), b(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(), b.normal());
}

TEST(SeededRandom, NormalsHaveUnitVariance) {
  SeededRandom r(3);
  double sum = 0, squares = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x, squares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(squares / n, 1.0, 4.0 * std::sqrt(2.0 / n));
}

TEST(Designs, FullFactorialIsEveryCombinationLastFactorFastest) {
  const auto points = full_factorial({2, 3});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (std::vector<size_t>{0, 0}));
  EXPECT_EQ(points[1], (std::vector<size_t>{0, 1}));
  EXPECT_EQ(points[5], (std::vector<size_t>{1, 2}));
  EXPECT_EQ(std::set(points.begin(), points.end()).size(), 6u);
  EXPECT_EQ(full_factorial({3, 3, 2, 4}).size(), 72u);
}

TEST(Designs, OneAtATimeIsTheBaseThenEachFactorsLevels) {
  const auto points = one_at_a_time({2, 3});
  ASSERT_EQ(points.size(), 1u + 2u + 3u);
  EXPECT_FALSE(points[0][0] || points[0][1]);
  EXPECT_EQ(points[1][0], 0u);
  EXPECT_FALSE(points[1][1]);
  EXPECT_EQ(points[5][1], 2u);
  EXPECT_FALSE(points[5][0]);
}

TEST(Designs, LatinHypercubeHasOnePointInEachStratumOfEveryFactor) {
  SeededRandom r(11);
  const size_t n = 17, k = 4;
  const auto points = latin_hypercube(k, n, r);
  ASSERT_EQ(points.size(), n);
  for (size_t j = 0; j < k; ++j) {
    std::set<size_t> strata;
    for (const auto& p : points) {
      ASSERT_GE(p[j], 0.0);
      ASSERT_LT(p[j], 1.0);
      strata.insert(static_cast<size_t>(p[j] * n));
    }
    EXPECT_EQ(strata.size(), n) << "factor " << j;
  }
  SeededRandom same(11), other(12);
  EXPECT_EQ(latin_hypercube(k, n, same), points);
  EXPECT_NE(latin_hypercube(k, n, other), points);
}

TEST(Designs, CentralCompositeHasCornersAxialPointsAndTheCentre) {
  for (size_t k : {1u, 2u, 3u, 4u}) {
    const auto points = central_composite(k);
    EXPECT_EQ(points.size(), (1u << k) + 2 * k + 1) << "k = " << k;
    EXPECT_EQ(points.back(), std::vector<double>(k, 0.0));
    for (const auto& p : points)
      for (double c : p) EXPECT_TRUE(c == -1.0 || c == 0.0 || c == 1.0);
  }
  const auto three = central_composite(3);
  EXPECT_EQ(three[0], (std::vector<double>{-1, -1, -1}));
  EXPECT_EQ(three[7], (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(three[8], (std::vector<double>{-1, 0, 0}));
  EXPECT_EQ(three[13], (std::vector<double>{0, 0, 1}));
}

TEST(Designs, MonteCarloDrawsFromTheDistributionsBySeed) {
  const std::vector<Distribution> d = {{Distribution::Kind::Normal, 80.0, 2.0}, {Distribution::Kind::Uniform, 1.0, 3.0}};
  SeededRandom a(5), b(5), c(6);
  const auto points = monte_carlo(d, 2000, a);
  EXPECT_EQ(monte_carlo(d, 2000, b), points);
  EXPECT_NE(monte_carlo(d, 2000, c), points);
  double mean = 0;
  for (const auto& p : points) {
    mean += p[0] / 2000;
    EXPECT_GE(p[1], 1.0);
    EXPECT_LT(p[1], 3.0);
  }
  EXPECT_NEAR(mean, 80.0, 4 * 2.0 / std::sqrt(2000.0));
}

TEST(Designs, StudyPointsCarryTheTextAndTheNumberOfEachValue) {
  StudySpec s;
  s.factors = {{"E", "seat.materials.0.E", {"190 GPa", "200 GPa"}, {}, {}}, {"I", "seat.sections.0.Iz", {"6e-8"}, {}, {}}};
  const std::vector<Point> ff = design_points(s);
  ASSERT_EQ(ff.size(), 2u);
  EXPECT_EQ(ff[1].values[0], "200 GPa");
  EXPECT_EQ(ff[1].numbers[0], 200.0);
  EXPECT_EQ(ff[1].numbers[1], 6e-8);
  s.design.type = DesignType::CentralComposite;
  s.factors[0].range = {1.0, 3.0};
  s.factors[1].range = {0.1, 0.2};
  const std::vector<Point> ccd = design_points(s);
  ASSERT_EQ(ccd.size(), 9u);
  EXPECT_EQ(ccd[0].values[0], "1");
  EXPECT_EQ(ccd[3].values[1], "0.2");
  EXPECT_EQ(ccd[8].numbers[0], 2.0);
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.1e11), "2.1e+11");
}

}  // namespace
}  // namespace sim::study
