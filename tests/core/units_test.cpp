// Tests sim/core/units.cpp: parsing, dimensions and the two unit systems.
#include "sim/core/units.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sim {
namespace {

TEST(Units, ParsesCompoundUnitsToSi) {
  EXPECT_DOUBLE_EQ(parse_unit("in", UnitSystem::SI).factor, 0.0254);
  EXPECT_DOUBLE_EQ(parse_unit("ft/s", UnitSystem::SI).factor, 0.3048);
  EXPECT_DOUBLE_EQ(parse_unit("lbf*in", UnitSystem::SI).factor, 4.4482216152605 * 0.0254);
  EXPECT_DOUBLE_EQ(parse_unit("N·s/m", UnitSystem::SI).factor, 1.0);
  EXPECT_NEAR(parse_unit("lbf*s^2/in", UnitSystem::SI).factor, 175.126835, 1e-6);
  EXPECT_DOUBLE_EQ(parse_unit("1/in", UnitSystem::SI).factor, 1.0 / 0.0254);
  EXPECT_DOUBLE_EQ(parse_unit("deg", UnitSystem::SI).factor, kPi / 180.0);
  EXPECT_DOUBLE_EQ(parse_unit("kN", UnitSystem::SI).factor, 1000.0);
  EXPECT_DOUBLE_EQ(parse_unit("N m", UnitSystem::SI).factor, 1.0);
}

TEST(Units, DimensionsCancelLetterByLetter) {
  EXPECT_EQ(parse_unit("N", UnitSystem::SI).dim, (Dimension{1, 1, -2, 0}));
  EXPECT_EQ(parse_unit("lbf*in/rad", UnitSystem::SI).dim, quantity_info(Quantity::RotationalStiffness).dim);
  EXPECT_EQ(parse_unit("kg*m/s^2", UnitSystem::SI).dim, parse_unit("N", UnitSystem::SI).dim);
  EXPECT_EQ(parse_unit("psi", UnitSystem::SI).dim, quantity_info(Quantity::Stress).dim);
}

TEST(Units, GravityUnitDependsOnTheSystem) {
  EXPECT_DOUBLE_EQ(parse_unit("g", UnitSystem::SI).factor, 9.80665);
  EXPECT_DOUBLE_EQ(parse_unit("g", UnitSystem::English).factor, 386.09 * 0.0254);
}

TEST(Units, DefaultUnitsOfEachSystem) {
  EXPECT_DOUBLE_EQ(default_factor(Quantity::Length, UnitSystem::English), 0.0254);
  EXPECT_DOUBLE_EQ(default_factor(Quantity::Force, UnitSystem::English), 4.4482216152605);
  EXPECT_DOUBLE_EQ(default_factor(Quantity::Angle, UnitSystem::SI), kPi / 180.0);
  EXPECT_DOUBLE_EQ(default_factor(Quantity::Mass, UnitSystem::SI), 1.0);
  EXPECT_NEAR(default_factor(Quantity::Inertia, UnitSystem::English), 0.112984829, 1e-9);
  // Every quantity's two defaults have the quantity's dimension.
  for (int q = 0; q <= static_cast<int>(sim::kLastQuantity); ++q) {
    const QuantityInfo& info = quantity_info(static_cast<Quantity>(q));
    EXPECT_EQ(parse_unit(info.si_unit, UnitSystem::SI).dim, info.dim) << info.name;
    EXPECT_EQ(parse_unit(info.english_unit, UnitSystem::English).dim, info.dim) << info.name;
  }
}

TEST(Units, RejectsUnknownAndMalformedUnits) {
  EXPECT_THROW(parse_unit("furlong", UnitSystem::SI), std::invalid_argument);
  EXPECT_THROW(parse_unit("m/", UnitSystem::SI), std::invalid_argument);
  EXPECT_THROW(parse_unit("", UnitSystem::SI), std::invalid_argument);
  EXPECT_THROW(parse_unit("m^x", UnitSystem::SI), std::invalid_argument);
}

}  // namespace
}  // namespace sim
