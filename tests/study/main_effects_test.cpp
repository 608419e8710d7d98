// Tests sim/study/main_effects.cpp against hand computations: the level effects of a 2 × 3 full
// factorial whose response is known, and the standardised regression coefficients of an exactly
// linear response in two uncorrelated factors.
#include "sim/study/main_effects.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim::study {
namespace {

TEST(MainEffects, LevelMeansMinusTheGrandMeanOfASmallFullFactorial) {
  // y = 1 2 3 for A = lo and 4 5 6 for A = hi, across B = x y z. Grand mean 3.5; A: means 2 and
  // 5, effects -1.5 and +1.5, range 3; B: means 2.5 3.5 4.5, effects -1 0 +1, range 2.
  const std::vector<std::vector<std::string>> labels{{"lo", "x"}, {"lo", "y"}, {"lo", "z"},
                                                     {"hi", "x"}, {"hi", "y"}, {"hi", "z"}};
  const auto e = level_effects(labels, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].levels, (std::vector<std::string>{"lo", "hi"}));
  EXPECT_DOUBLE_EQ(e[0].effects[0], -1.5);
  EXPECT_DOUBLE_EQ(e[0].effects[1], 1.5);
  EXPECT_DOUBLE_EQ(e[0].sensitivity, 3.0);
  EXPECT_EQ(e[1].levels, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_DOUBLE_EQ(e[1].effects[0], -1.0);
  EXPECT_DOUBLE_EQ(e[1].effects[1], 0.0);
  EXPECT_DOUBLE_EQ(e[1].effects[2], 1.0);
  EXPECT_DOUBLE_EQ(e[1].sensitivity, 2.0);
}

TEST(MainEffects, APointWithoutAValueIsLeftOut) {
  // Without the 6: grand mean 3; A hi: (4 + 5)/2 = 4.5, effect 1.5; A lo: 2, effect -1.
  const auto e = level_effects({{"lo"}, {"lo"}, {"lo"}, {"hi"}, {"hi"}, {"hi"}}, {1.0, 2.0, 3.0, 4.0, 5.0, std::nullopt});
  EXPECT_DOUBLE_EQ(e[0].effects[0], -1.0);
  EXPECT_DOUBLE_EQ(e[0].effects[1], 1.5);
}

TEST(MainEffects, StandardisedCoefficientsOfALinearResponse) {
  // y = 3·a − b over the four corners of a square: a and b uncorrelated with equal sd s, so
  // sd(y) = s·√10 and the SRCs are 3/√10 and −1/√10; their squares add up to 1.
  const std::vector<std::vector<double>> x{{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  std::vector<double> y;
  for (const auto& p : x) y.push_back(3.0 * p[0] - p[1]);
  const auto src = standardised_coefficients(x, y);
  ASSERT_TRUE(src.has_value());
  EXPECT_NEAR((*src)[0], 3.0 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR((*src)[1], -1.0 / std::sqrt(10.0), 1e-12);
  EXPECT_FALSE(standardised_coefficients(x, {1, 1, 1, 1}).has_value());
  EXPECT_FALSE(standardised_coefficients({{0, 0}, {1, 1}}, {0, 1}).has_value());
}

}  // namespace
}  // namespace sim::study
