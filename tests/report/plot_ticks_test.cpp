// Tests report/plot_ticks.cpp and report/display_units.cpp: nice axis ticks, number formatting,
// SI -> display unit factors.
#include <gtest/gtest.h>

#include <cmath>

#include "report/display_units.h"
#include "report/plot_ticks.h"

namespace report {
namespace {

bool is_nice(double step) {
  const double p = std::pow(10.0, std::floor(std::log10(step)));
  const double m = step / p;
  for (double n : {1.0, 2.0, 2.5, 5.0})
    if (std::abs(m - n) < 1e-9) return true;
  return false;
}

TEST(NiceTicks, CoverTheDataWithNiceStepsAndFewTicks) {
  const double cases[][2] = {{0, 97}, {-3.2, 17.9}, {-412.0, 38.5}, {0.0012, 0.0047}, {0, 300}, {-60.1, 60.1}, {1e5, 3.3e5}};
  for (const auto& c : cases) {
    const Ticks t = nice_ticks(c[0], c[1], 6);
    EXPECT_LE(t.lo, c[0]) << c[0] << ".." << c[1];
    EXPECT_GE(t.hi, c[1]) << c[0] << ".." << c[1];
    EXPECT_TRUE(is_nice(t.step)) << t.step;
    EXPECT_GE(t.values.size(), 4u);
    EXPECT_LE(t.values.size(), 10u);
    // The axis wastes less than one step on each side.
    EXPECT_LT(c[0] - t.lo, t.step + 1e-12);
    EXPECT_LT(t.hi - c[1], t.step + 1e-12);
    ASSERT_EQ(t.labels.size(), t.values.size());
  }
}

TEST(NiceTicks, KnownAxes) {
  const Ticks a = nice_ticks(0.0, 97.0, 6);
  EXPECT_DOUBLE_EQ(a.step, 20.0);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 100.0);
  EXPECT_EQ(a.labels.front(), "0");
  EXPECT_EQ(a.labels.back(), "100");
  const Ticks b = nice_ticks(0.0, 14.0, 6);  // 14/6 = 2.33 -> 2.5
  EXPECT_DOUBLE_EQ(b.step, 2.5);
  EXPECT_EQ(b.labels[1], "2.5");
  EXPECT_EQ(b.labels[2], "5.0");
  const Ticks c = nice_ticks(-45.0, 48.0, 6);
  EXPECT_DOUBLE_EQ(c.step, 20.0);
  EXPECT_EQ(c.labels.front(), "\u221260");  // a real minus sign
  EXPECT_EQ(c.labels[3], "0");             // never "-0"
}

TEST(NiceTicks, DegenerateRangeIsWidened) {
  const Ticks t = nice_ticks(5.0, 5.0, 6);
  EXPECT_LT(t.lo, 5.0);
  EXPECT_GT(t.hi, 5.0);
  const Ticks z = nice_ticks(0.0, 0.0, 6);
  EXPECT_LT(z.lo, 0.0);
  EXPECT_GT(z.hi, 0.0);
}

TEST(NiceStep, RoundsUpToOneTwoTwoFiveFive) {
  EXPECT_DOUBLE_EQ(nice_step_at_least(0.7), 1.0);
  EXPECT_DOUBLE_EQ(nice_step_at_least(1.3), 2.0);
  EXPECT_DOUBLE_EQ(nice_step_at_least(2.2), 2.5);
  EXPECT_DOUBLE_EQ(nice_step_at_least(3.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_step_at_least(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_step_at_least(0.031), 0.05);
}

TEST(FormatNumber, SignificantDigitsAndMinus) {
  EXPECT_EQ(format_number(412.0, 4), "412.0");
  EXPECT_EQ(format_number(-6.4123, 3), "\u22126.41");
  EXPECT_EQ(format_number(0.0, 4), "0");
  EXPECT_EQ(format_number(12345678.0, 3), "1.23e+07");
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
}

// Issue 18: the chest's 60 g limit over a 56 g curve sat on the plot's top edge (ticks 0..60),
// invisible though the legend listed it. Levels stay strictly inside; one inside already changes
// nothing.
TEST(NiceTicks, LimitLinesStayInsideTheFrame) {
  const Ticks plain = nice_ticks(0.0, 56.0, 6);
  ASSERT_DOUBLE_EQ(plain.hi, 60.0);  // the case: the limit on the edge
  const Ticks t = nice_ticks_holding(0.0, 56.0, {60.0}, 6);
  EXPECT_GT(t.hi, 60.0 + 0.25 * t.step);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  const Ticks both = nice_ticks_holding(-40.0, 40.0, {-40.0, 40.0}, 6);
  EXPECT_LT(both.lo, -40.0);
  EXPECT_GT(both.hi, 40.0);
  const Ticks inside = nice_ticks_holding(0.0, 56.0, {30.0}, 6);
  EXPECT_EQ(inside.values, plain.values);
  // A level beyond the data is brought in, and kept off the edge.
  const Ticks above = nice_ticks_holding(0.0, 10.0, {20.0}, 6);
  EXPECT_GT(above.hi, 20.0);
}

TEST(DisplayUnit, ConvertsOnlyForDisplay) {
  // 1 g is 9.80665 m/s^2 (units.h); 1000 lbf is 4448.2216 N; 1 kN is 1000 N.
  const DisplayUnit g = display_unit("m/s^2", sim::UnitSystem::SI);
  EXPECT_EQ(g.label, "g");
  EXPECT_NEAR(sim::kStandardGravity * g.scale, 1.0, 1e-15);
  const DisplayUnit lbf = display_unit("N", sim::UnitSystem::English);
  EXPECT_EQ(lbf.label, "lbf");
  EXPECT_NEAR(4448.2216152605 * lbf.scale, 1000.0, 1e-9);
  const DisplayUnit kn = display_unit("N", sim::UnitSystem::SI);
  EXPECT_EQ(kn.label, "kN");
  EXPECT_NEAR(6672.0 * kn.scale, 6.672, 1e-12);
  EXPECT_NEAR(display_unit("m", sim::UnitSystem::English).scale * 0.0254, 1.0, 1e-12);
  EXPECT_EQ(display_unit("1", sim::UnitSystem::SI).label, "");
  EXPECT_EQ(display_unit("rad", sim::UnitSystem::SI).label, "deg");
  EXPECT_NEAR(display_unit("rad", sim::UnitSystem::SI).scale * 3.14159265358979323846, 180.0, 1e-12);
  EXPECT_EQ(display_unit("rad/s", sim::UnitSystem::SI).label, "rad/s");  // unknown: shown as is
}

}  // namespace
}  // namespace report
