// Vent and fabric flow against the closed forms of isentropic nozzle flow.
#include "sim/airbag/orifice_flow.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim::airbag {
namespace {

constexpr double k = 1.4, Cd = 0.65, A = 2e-3;

// The textbook form in temperature (Anderson §5.4), independent of the code's log1p form.
double textbook(double p_u, double T_u, double R, double r) {
  return Cd * A * p_u * std::sqrt(2.0 * k / ((k - 1.0) * R * T_u) * (std::pow(r, 2.0 / k) - std::pow(r, (k + 1.0) / k)));
}

TEST(OrificeFlow, CriticalPressureRatioIs0528ForAir) {
  EXPECT_NEAR(critical_pressure_ratio(1.4), 0.528282, 1e-6);
  EXPECT_NEAR(critical_pressure_ratio(1.3), std::pow(2.0 / 2.3, 1.3 / 0.3), 1e-15);
}

TEST(OrificeFlow, SubsonicMatchesTheTextbookForm) {
  const double R = 287.05, T = 450.0, p_u = 150e3, rho = p_u / (R * T);
  for (double r : {0.6, 0.8, 0.95, 0.999}) EXPECT_NEAR(orifice_mass_flow(Cd, A, k, p_u, rho, r * p_u) / textbook(p_u, T, R, r), 1.0, 1e-10) << r;
}

TEST(OrificeFlow, ChokedBelowTheCriticalRatioDoesNotDependOnTheDownstreamPressure) {
  const double R = 287.05, T = 600.0, p_u = 400e3, rho = p_u / (R * T);
  const double choked = Cd * A * std::sqrt(k * p_u * rho * std::pow(2.0 / (k + 1.0), (k + 1.0) / (k - 1.0)));
  for (double r : {0.1, 0.3, 0.5, 0.52})
    EXPECT_NEAR(orifice_mass_flow(Cd, A, k, p_u, rho, r * p_u) / choked, 1.0, 1e-12) << r;
  // Continuous at the critical ratio, and less flow just above it.
  const double rc = critical_pressure_ratio(k);
  EXPECT_NEAR(orifice_mass_flow(Cd, A, k, p_u, rho, rc * p_u) / choked, 1.0, 1e-12);
  EXPECT_LT(orifice_mass_flow(Cd, A, k, p_u, rho, (rc + 0.01) * p_u), choked);
}

// D-6: no 0/0 as the bag pressure comes down to the atmosphere; the incompressible limit.
TEST(OrificeFlow, TendsToTheIncompressibleOrificeAtEqualPressures) {
  const double p_d = 101325.0, rho = 1.2;
  EXPECT_EQ(orifice_mass_flow(Cd, A, k, p_d, rho, p_d), 0.0);
  EXPECT_EQ(orifice_mass_flow(Cd, A, k, p_d * (1 - 1e-3), rho, p_d), 0.0);  // no reverse flow
  for (double rel : {1e-4, 1e-8, 1e-12}) {
    const double p_u = p_d + rel * p_d, dp = p_u - p_d;  // Δp as the code sees it, after rounding p_u
    const double m = orifice_mass_flow(Cd, A, k, p_u, rho, p_d);
    ASSERT_TRUE(std::isfinite(m));
    // ṁ = C_d A sqrt(2ρΔp)·(1 + O(Δp/p)).
    EXPECT_NEAR(m / (Cd * A * std::sqrt(2.0 * rho * dp)), 1.0, 2.0 * rel) << rel;
  }
}

TEST(FabricLeak, IsDensityTimesPermeabilityAreaAndPressureDifference) {
  EXPECT_DOUBLE_EQ(fabric_leak(2e-6, 1.5, 130e3, 1.4, 100e3), 1.4 * 2e-6 * 1.5 * 30e3);
  EXPECT_EQ(fabric_leak(2e-6, 1.5, 100e3, 1.4, 100e3), 0.0);
}

}  // namespace
}  // namespace sim::airbag
