// The WSU free-expanding bag (HSRI supplement §2.1) against the digest's derived checks: the mass
// balance D-1 (which needs the barred P̄0 of the leading factor), the membrane invariant D-2 and
// the vent limit D-6.
#include "sim/airbag/wsu_free_bag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/core/units.h"

namespace sim::airbag {
namespace {

WsuBagParams driver() {
  WsuBagParams p;
  p.rho0 = 1.2;
  p.R0 = 0.05;
  p.P0 = 2000.0;
  p.h = 3e-4;
  p.E = 2e7;
  p.t_begin = 0.001;
  p.inflow = 2.0;
  p.t_inflow_end = 0.03;
  p.vent_pressure = 10e3;
  p.vent_area = 1e-3;
  p.discharge = 0.6;
  return p;
}

WsuBagParams passenger() {
  WsuBagParams p = driver();
  p.variant = WsuVariant::Passenger;
  p.length = 0.5;
  p.E = 4e7;
  return p;
}

// Integrates to t_end at dt; outflow by the trapezoid of its values at the step ends (the inflow
// is piecewise constant on the step grid: exact as C·(TIEG − TBEG)).
struct FreeRun {
  WsuFreeState s;
  double outflow = 0.0;     // kg, ∫ṁ_out dt
  double invariant_drift = 0.0;  // max |Δ(P R − B8 ln R)| / (P0 R0 + B8)
  double P_max = 0.0;
};

FreeRun run(const WsuBagParams& p, double t_end, double dt) {
  FreeRun r{wsu_initial_state(p)};
  const double B8 = p.membrane(), I0 = p.P0 * p.R0 - B8 * std::log(p.R0);
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) {
    const double out0 = wsu_free_rates(p, r.s).outflow;
    wsu_free_step(p, r.s, dt);
    r.s.t = (i + 1) * dt;  // the grid without drift, so TBEG and TIEG fall on step ends
    r.outflow += 0.5 * dt * (out0 + wsu_free_rates(p, r.s).outflow);
    r.invariant_drift = std::max(r.invariant_drift, std::abs(r.s.P * r.s.R - B8 * std::log(r.s.R) - I0) / (p.P0 * p.R0 + B8));
    r.P_max = std::max(r.P_max, r.s.P);
  }
  return r;
}

// The vent always open (P_v = 0): its flow is then continuous in time, which the trapezoid of the
// check needs (a vent opening at P_v steps the flow inside a step).
// TBEG and TIEG on a binary step grid, so that no RK4 stage straddles an inflow switch.
void expect_mass_balance_and_membrane_law(WsuBagParams p) {
  const double dt = 1.0 / 1048576.0;  // 2^-20 s
  p.vent_pressure = 0.0;
  p.t_begin = 1024 * dt;
  p.t_inflow_end = 31457 * dt;
  p.validate();
  const WsuFreeState s0 = wsu_initial_state(p);
  const FreeRun r = run(p, 41943 * dt, dt);  // 40 ms: the bag still well above P = 0, where the vent's sqrt(P) is not smooth
  const double inflow = p.inflow * (p.t_inflow_end - p.t_begin);
  // D-1: ρ0 (P̄/P̄0)^(1/k) · V = m(TBEG) + ∫ (C − ṁ_out) dt.
  EXPECT_NEAR(wsu_gas_mass(p, r.s), wsu_gas_mass(p, s0) + inflow - r.outflow, 1e-6 * inflow);
  EXPECT_GT(r.outflow, 0.05 * inflow);  // the vent opened
  // D-2: P R − B8 ln R is conserved by the free bag.
  EXPECT_LT(r.invariant_drift, 1e-12);  // RK4 at 2^-20 s: ~5e-14
  EXPECT_GT(r.s.R, 2.0 * p.R0);
}

TEST(WsuFreeBag, DriverBagKeepsItsMassBalanceAndMembraneLaw) { expect_mass_balance_and_membrane_law(driver()); }
TEST(WsuFreeBag, PassengerBagKeepsItsMassBalanceAndMembraneLaw) { expect_mass_balance_and_membrane_law(passenger()); }

// A sealed bag holds what came in, exactly: with the barred P̄0 in (2.1-a)'s leading factor
// (the OCR's unbarred P0 would scale the mass added by (P̄0/P0)^(1/k), a factor of 15 here).
TEST(WsuFreeBag, SealedBagHoldsItsInitialMassPlusTheInflow) {
  WsuBagParams p = driver();
  p.vent_area = 0.0;
  const FreeRun r = run(p, 0.02, 1e-6);
  const double m0 = wsu_gas_mass(p, wsu_initial_state(p)), added = p.inflow * (0.02 - p.t_begin);
  EXPECT_NEAR(wsu_gas_mass(p, r.s), m0 + added, 1e-9 * added);
  EXPECT_EQ(r.outflow, 0.0);
}

// D-6: the vent's expansion factor is 1 at P = 0 (no 0/0) and matches the printed form elsewhere.
TEST(WsuFreeBag, VentExpansionFactorTendsToOneAtAtmosphericPressure) {
  const WsuBagParams p = driver();
  const double R = 0.2;
  EXPECT_DOUBLE_EQ(wsu_expansion_factor_squared(p, R, 0.0), 1.0);
  for (double P : {1e-9, 1e-3, 1.0}) {
    const double Y2 = wsu_expansion_factor_squared(p, R, P);
    ASSERT_TRUE(std::isfinite(Y2));
    EXPECT_NEAR(Y2, 1.0, 2.0 * P / p.p_atm) << P;  // Y² = 1 − 1.29 P/p_atm + …
  }
  // The printed B-terms at 50 kPa gauge.
  const double k = p.k, P = 50e3, B6 = p.p_atm / (P + p.p_atm), B7 = p.vent_area * p.vent_area / (kPi * kPi * std::pow(R, 4));
  const double printed = k / (k - 1) * std::pow(B6, 2 / k) * (1 - std::pow(B6, (k - 1) / k)) * (1 - B7) /
                         ((1 - B6) * (1 - B7 * std::pow(B6, 2 / k)));
  EXPECT_NEAR(wsu_expansion_factor_squared(p, R, P) / printed, 1.0, 1e-12);
  EXPECT_EQ(wsu_free_rates(p, {0.01, R, 0.0}).outflow, 0.0);  // below P_v the vent is shut
}

TEST(WsuFreeBag, InactiveBeforeInflationStarts) {
  const WsuBagParams p = driver();
  WsuFreeState s = wsu_initial_state(p);
  wsu_free_step(p, s, 0.5 * p.t_begin);
  EXPECT_EQ(s.R, p.R0);
  EXPECT_EQ(s.P, p.P0);
}

TEST(WsuFreeBag, PassengerBagWithoutLengthIsRejected) {
  WsuBagParams p = passenger();
  p.length = 0.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("L:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace sim::airbag
