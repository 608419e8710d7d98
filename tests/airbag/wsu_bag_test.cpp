// The WSU bag after contact (HSRI supplement §2.3–2.5, §2.7) against the digest's derived checks:
// the contacted-bag invariant D-3 (and the mass balance D-1 through it), the geometry identities
// D-4, the force D-5, the column collapsing at FMAX with the α iteration, rebound and bottoming.
#include "sim/airbag/wsu_bag.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/units.h"

namespace sim::airbag {
namespace {

WsuBagParams driver_bag() {
  WsuBagParams p;
  p.rho0 = 1.2;
  p.R0 = 0.14;  // stable branch: P (π A1 + H) < D4 (docs/airbag.md)
  p.P0 = 0.0;
  p.h = 4e-4;
  p.E = 1.13e7;
  p.t_begin = 0.0;
  p.inflow = 3.0;
  p.t_inflow_end = 0.025;
  p.vent_pressure = 5e3;
  p.vent_area = 2e-3;
  p.discharge = 0.6;
  return p;
}

WsuBagParams passenger_bag() {
  WsuBagParams p = driver_bag();
  p.variant = WsuVariant::Passenger;
  p.length = 0.5;
  p.E = 4e7;
  return p;
}

// D-3: with α constant (here the plates driven by A1(t) alone), P (2 A1 + H) − D4 ln(π A1 + H) is
// what the second row of (2.3-a, b) conserves, whatever the gas flows; and the first row is the
// mass balance D-1: ρ(P) D1 changes by ∫(C − ṁ_out).
void expect_contacted_invariants(const WsuBagParams& p) {
  const double E = p.E, dt = 1e-4;
  WsuContactedState s{0.0, 10e3};
  double A1 = 0.2, inflow = 0.0, outflow = 0.0;
  const double I0 = wsu_contacted_invariant(p, E, A1, s), m0 = wsu_contacted_mass(p, A1, s);
  double drift = 0.0;
  for (int i = 0; i < 200; ++i) {  // 20 ms: the plates close by 2·0.06 m, half the time inflating
    const double A1_next = 0.2 - 0.06 * (i + 1) / 200.0;
    WsuContactedRates mean;
    wsu_contacted_step(p, E, i < 100, A1, A1_next, dt, s, &mean);
    A1 = A1_next;
    inflow += mean.inflow * dt;
    outflow += mean.outflow * dt;
    drift = std::max(drift, std::abs(wsu_contacted_invariant(p, E, A1, s) - I0));
  }
  EXPECT_GT(s.H, 0.05);       // the flat grew
  EXPECT_GT(outflow, 1e-3);   // the vent flowed (kg)
  EXPECT_LT(drift, 1e-9 * wsu_contacted_membrane(p, E));
  EXPECT_NEAR(wsu_contacted_mass(p, A1, s), m0 + inflow - outflow, 1e-6 * (m0 + inflow));
}

TEST(WsuContactedBag, DriverBagKeepsItsMembraneInvariantAndMassBalance) { expect_contacted_invariants(driver_bag()); }

TEST(WsuContactedBag, PassengerBagKeepsItsMembraneInvariantAndMassBalance) { expect_contacted_invariants(passenger_bag()); }

// D-3's corollary for the driver bag: D4 = 4hE = 2 B8, so the contacted membrane law continues the
// free bag's at contact (H = 0, A1 = R): d(P·2A1) = D4 dA1/A1 ⇔ d(P R) = B8 dR/R. The passenger
// bag's D4 = hE is half of 2 B8 (A10, kept as printed).
TEST(WsuContactedBag, DriverMembraneContinuesTheFreeBagsAtContact) {
  const WsuBagParams d = driver_bag(), q = passenger_bag();
  EXPECT_DOUBLE_EQ(wsu_contacted_membrane(d, d.E), 2.0 * d.membrane());
  EXPECT_DOUBLE_EQ(wsu_contacted_membrane(q, q.E), 0.5 * 2.0 * q.membrane());
}

// D-4: D2·A1 = ∂D1/∂H and 2 D3 = ∂D1/∂A1 (central differences, both variants); the driver's D1 is
// the exact flattened sphere (Pappus: a disc of radius H/2 and thickness 2A1 plus the half-disc of
// radius A1 swept round it) less the torus term (π²/2) A1² H.
TEST(WsuContactedBag, GeometryIdentities) {
  for (const WsuBagParams& p : {driver_bag(), passenger_bag()}) {
    const double A1 = 0.17, H = 0.12, e = 1e-6;
    const double dH = (wsu_contacted_volume(p, A1, H + e) - wsu_contacted_volume(p, A1, H - e)) / (2 * e);
    const double dA = (wsu_contacted_volume(p, A1 + e, H) - wsu_contacted_volume(p, A1 - e, H)) / (2 * e);
    EXPECT_NEAR(wsu_volume_by_flat(p, A1, H), dH, 1e-8);
    EXPECT_NEAR(2.0 * wsu_half_volume_by_gap(p, A1, H), dA, 1e-8);
  }
  const WsuBagParams p = driver_bag();
  const double A1 = 0.17, H = 0.12;
  const double pappus = kPi * H * H / 4.0 * 2.0 * A1 + 2.0 * kPi * (H / 2.0 + 4.0 * A1 / (3.0 * kPi)) * kPi * A1 * A1 / 2.0;
  EXPECT_NEAR(wsu_contacted_volume(p, A1, H) + kPi * kPi / 2.0 * A1 * A1 * H, pappus, 1e-15);
  EXPECT_NEAR(wsu_contacted_volume(p, A1, 0.0), p.volume(A1), 1e-15);  // H = 0: the free sphere
  const WsuBagParams q = passenger_bag();  // the stadium × L is exact
  EXPECT_NEAR(wsu_contacted_volume(q, A1, H), q.length * (kPi * A1 * A1 + 2.0 * A1 * H), 1e-15);
}

// D-5: the driver bag's F_T is the gauge pressure on the flat disc of diameter H; G1 scales it.
TEST(WsuContactedBag, DriverForceIsPressureTimesTheFlatDisc) {
  const WsuContactedState s{0.2, 30e3};
  EXPECT_NEAR(wsu_contact_force(driver_bag(), s, 1.0, 0.0), 30e3 * kPi * 0.1 * 0.1, 1e-9);
  EXPECT_NEAR(wsu_contact_force(driver_bag(), s, 0.25, 0.0), 0.25 * 30e3 * kPi * 0.1 * 0.1, 1e-9);
  EXPECT_NEAR(wsu_contact_force(passenger_bag(), s, 1.0, 0.35), kPi / 4.0 * 30e3 * 0.2 * 0.35, 1e-9);  // as printed
}

// The α iteration on a force linear in α: bisection to FOREPS, the bounds when the bag alone holds
// or even the whole movement to the column does not.
TEST(WsuColumn, AlphaIterationConvergesToTheCollapseLoad) {
  const auto linear = [](double f0, double f1) { return [=](double a) { return f0 + (f1 - f0) * a; }; };
  const ColumnSplit s = split_torso_movement(linear(1000.0, 5000.0), 3000.0, 0.5);
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.force, 3000.0, 0.5);
  EXPECT_NEAR(s.alpha, 0.5, 0.5 / 4000.0);
  EXPECT_GT(s.iterations, 0);
  EXPECT_EQ(split_torso_movement(linear(1000.0, 2900.0), 3000.0, 0.5).alpha, 1.0);
  EXPECT_EQ(split_torso_movement(linear(3500.0, 5000.0), 3000.0, 0.5).alpha, 0.0);
  const ColumnSplit tight = split_torso_movement(linear(1000.0, 5000.0), 3000.0 + 1e-3, 1e-9);
  EXPECT_TRUE(tight.converged);
  EXPECT_LE(tight.iterations, 60);
}

WsuAirbagParams airbag() {
  WsuAirbagParams p;
  p.bag = driver_bag();
  p.rebound_modulus = 2.26e7;
  p.torso_half_depth = 0.1;
  p.bottomed_stiffness = 1e6;
  p.max_collapse = 0.06;
  p.collapse_force = 1500.0;
  p.force_tolerance = 1.0;
  return p;
}

// A torso at x_T, from x = −0.25 m, moving along the axis: the bag (centre 0.3 m) inflates free
// until it touches (the torso's front x + 0.1 m at the bag's rear 0.3 m − R: after the inflation
// has ended), then the torso pushes on at `speed` until t_turn, and comes back.
struct Drive {
  WsuBagState s;
  double F_before_collapse_max = 0.0, F_collapsing_min = 1e30, F_collapsing_max = 0.0;
  double F_after_max = 0.0, travel_max = 0.0;
  bool collapsed = false, rebounded = false, bottomed = false, all_converged = true;
};

Drive drive(const WsuAirbagParams& p, double speed, double t_turn, double t_end) {
  Drive d{wsu_initial(p)};
  const double dt = 1e-4;
  double x = -0.25;
  for (long i = 1; i <= std::lround(t_end / dt); ++i) {
    const double t = i * dt;
    x += (t < t_turn ? speed : -speed) * dt;
    wsu_commit(p, d.s, t, dt, Eigen::Vector3d(x, 0, 0), [&](double R) { return x + 0.1 > 0.3 - R; });
    d.all_converged = d.all_converged && d.s.alpha_converged;
    if (d.s.collapsing) {
      d.collapsed = true;
      d.F_collapsing_min = std::min(d.F_collapsing_min, d.s.force);
      d.F_collapsing_max = std::max(d.F_collapsing_max, d.s.force);
    } else if (!d.collapsed) {
      d.F_before_collapse_max = std::max(d.F_before_collapse_max, d.s.force);
    } else if (!d.s.rebounding) {
      d.F_after_max = std::max(d.F_after_max, d.s.force);
    }
    d.rebounded = d.rebounded || d.s.rebounding;
    d.bottomed = d.bottomed || d.s.phase == WsuPhase::Bottomed;
    d.travel_max = std::max(d.travel_max, d.s.travel);
  }
  return d;
}

// §2.5: the column holds F_T at FMAX (within FOREPS) once the bag would pass it, its travel grows
// until CDMAX, after which the bag alone takes the movement and the force rises past FMAX.
TEST(WsuBag, ColumnCollapsesAtFmaxUntilItsTravelIsUsedUp) {
  const WsuAirbagParams p = airbag();
  const Drive d = drive(p, 6.0, 0.075, 0.075);
  ASSERT_TRUE(d.collapsed);
  EXPECT_TRUE(d.all_converged);
  EXPECT_LE(d.F_before_collapse_max, p.collapse_force + p.force_tolerance);
  EXPECT_NEAR(d.F_collapsing_min, p.collapse_force, p.force_tolerance);
  EXPECT_NEAR(d.F_collapsing_max, p.collapse_force, p.force_tolerance);
  EXPECT_DOUBLE_EQ(d.travel_max, p.max_collapse);
  EXPECT_GT(d.F_after_max, p.collapse_force + 100.0);
}

// Rebound (A13): the torso turning back stops the collapse, switches E to ECON (A7) and from then
// on A1 = A1R − D15/2: the half gap grows back by half the torso's return.
TEST(WsuBag, ReboundSwitchesTheModulusAndOpensTheGap) {
  WsuAirbagParams p = airbag();
  p.collapse_force = 1e6;  // no collapse: the gap follows the torso alone
  const Drive d = drive(p, 6.0, 0.060, 0.070);
  ASSERT_TRUE(d.rebounded);
  EXPECT_TRUE(d.s.econ);
  EXPECT_FALSE(d.collapsed);
  const double back = d.s.x_R.x() - d.s.x_prev.x();  // the torso's return since rebound began
  EXPECT_GT(back, 0.0);
  EXPECT_NEAR(d.s.A1, d.s.A1R + 0.5 * back, 1e-12);
}

// Bottoming (2.4): a torso pressing on past A1 = 0 meets F_B + k_B (x_T − x_B). (The report's D1
// at fixed gas volume drives H without bound as A1 → 0, so F_B is far beyond a real column's FMAX.)
TEST(WsuBag, BottomedBagIsALinearSpringFromTheForceAtBottoming) {
  WsuAirbagParams p = airbag();
  p.collapse_force = 1e9;  // no collapse
  const Drive d = drive(p, 8.0, 0.2, 0.1);
  ASSERT_TRUE(d.bottomed);
  ASSERT_EQ(d.s.phase, WsuPhase::Bottomed);
  const double x = d.s.x_prev.x();
  EXPECT_NEAR(wsu_force_now(p, d.s, d.s.x_prev), d.s.force_bottom + p.bottomed_stiffness * (x - d.s.x_B.x()), 1e-9);
  EXPECT_GT(wsu_force_now(p, d.s, d.s.x_prev), d.s.force_bottom);
}

// D-2 through the state machine: before contact the free bag keeps P R − B8 ln R.
TEST(WsuBag, FreePhaseKeepsTheMembraneInvariant) {
  const WsuAirbagParams p = airbag();
  WsuBagState s = wsu_initial(p);
  const double B8 = p.bag.membrane(), I0 = p.bag.P0 * p.bag.R0 - B8 * std::log(p.bag.R0);
  for (int i = 1; i <= 300; ++i) {
    wsu_commit(p, s, i * 1e-4, 1e-4, Eigen::Vector3d::Zero(), [](double) { return false; });
    ASSERT_NEAR(s.free.P * s.free.R - B8 * std::log(s.free.R), I0, 1e-10 * B8) << i;
  }
  EXPECT_EQ(s.phase, WsuPhase::Free);
  EXPECT_GT(s.free.R, 0.2);
}

}  // namespace
}  // namespace sim::airbag
