// Tests of the rupture law (sim/fe/rupture.h): a bar pulled to its rupture strain or stress opens
// at the increment that reaches it, a two-bar frame breaks at its fitting's allowable and the
// load redistributes to the other bar, and a piece that breaks loose is held by the quasi-static
// solver without making the tangent singular.
#include <cmath>

#include <gtest/gtest.h>

#include "fe_test_util.h"
#include "sim/fe/assembly.h"
#include "sim/fe/dynamic_solver.h"
#include "sim/fe/static_solver.h"

namespace sim::fe {
namespace {

using testing::all;
using testing::straight_beam;

constexpr double kE = 70e9, kYield = 300e6, kTangent = 1e9;
const Material kAluminium = trilinear_material(kE, 0.33, 2700, kYield, kTangent);
const Section kTube = round_tube(0.02, 0.002);

// The stress of the trilinear bar at axial strain ε past yield (material.h).
double bar_stress(double strain) { return kYield + kTangent * (strain - kYield / kE); }

// A bar of 4 elements along x, L = 1 m, clamped at node 1; node 5 is pulled along x to 0.2 m at
// t = 1 s (other DoFs held), solved at t = k/40: a uniform axial strain of k/200.
struct PulledBar {
  SeatModel model;
  SeatState state;
  explicit PulledBar(const RuptureLaw& law) {
    SeatSpec spec = straight_beam({0, 0, 0}, {1, 0, 0}, 4, kTube, kAluminium);
    for (BeamSpec& b : spec.beams) b.rupture = law;
    SupportSpec pulled{5, all(DofCode::Fixed), {}};
    pulled.code[0] = DofCode::Prescribed;
    pulled.prescribed[0] = ramp_table(0.2, 0.0, 1.0);
    spec.supports.push_back(pulled);
    model = build_seat_model(spec);
    state = initial_state(model);
  }
  // Solves up to step k; returns the step at which the first element opened (0: none).
  int pull_until_rupture(int last_step) {
    for (int k = 1; k <= last_step; ++k) {
      solve_equilibrium(model, state, k / 40.0, zero_load(model));
      if (!state.ruptures.empty()) return k;
    }
    return 0;
  }
};

TEST(Rupture, BarOpensAtTheIncrementThatReachesItsRuptureStrain) {
  RuptureLaw law;
  law.strain = 0.103;  // reached between k = 20 (strain 0.100) and k = 21 (0.105)
  PulledBar bar(law);
  ASSERT_EQ(bar.pull_until_rupture(30), 21);
  ASSERT_EQ(bar.state.ruptures.size(), 1u);  // one element opens; the others unload
  const Rupture& r = bar.state.ruptures.front();
  EXPECT_EQ(r.cause, RuptureCause::Strain);
  EXPECT_NEAR(r.value, 0.105, 1e-9);  // the bar's uniform strain u/L at the step
  EXPECT_DOUBLE_EQ(r.limit, 0.103);
  EXPECT_DOUBLE_EQ(r.time, 21 / 40.0);
  // The load it carried, σ(0.105)·A, is what the end transmitted.
  EXPECT_NEAR(r.force_W.norm(), bar_stress(0.105) * kTube.area, 1e-6 * bar_stress(0.105) * kTube.area);
  // The same load re-solved without the element: the bar carries nothing any more.
  EXPECT_NEAR(bar.state.reaction.head<3>().norm(), 0.0, 1e-6);
  for (int e = 0; e < bar.model.nbeam; ++e) EXPECT_NEAR(bar.state.beam_result[e].end_i_E.head<3>().norm(), 0.0, 1e-6);
}

TEST(Rupture, BarOpensAtTheIncrementThatReachesItsRuptureStress) {
  RuptureLaw law;
  law.stress = 380e6;  // σ(ε) reaches it at ε = 0.08429: between k = 16 (0.080) and k = 17 (0.085)
  PulledBar bar(law);
  ASSERT_EQ(bar.pull_until_rupture(30), 17);
  const Rupture& r = bar.state.ruptures.front();
  EXPECT_EQ(r.cause, RuptureCause::Stress);
  EXPECT_NEAR(r.value, bar_stress(0.085), 1e-6 * bar_stress(0.085));
  EXPECT_NEAR(bar.state.reaction.head<3>().norm(), 0.0, 1e-6);
}

TEST(Rupture, NothingOpensBelowTheLaw) {
  RuptureLaw law;
  law.strain = 0.5;
  PulledBar bar(law);
  EXPECT_EQ(bar.pull_until_rupture(40), 0);
  EXPECT_GT(bar.state.reaction.head<3>().norm(), 0.9 * bar_stress(0.2) * kTube.area);
}

const Material kSteel = elastic_material(200e9, 0.3, 7850);

// Node 2 between two collinear steel bars along x, 1 m each, clamped at nodes 1 and 3, with a
// fitting on bar 1 at node 2.
SeatModel two_bar_frame(const FittingLaw& fitting) {
  SeatSpec spec = straight_beam({0, 0, 0}, {2, 0, 0}, 2, kTube, kSteel);
  spec.beams[0].rupture.fitting[1] = fitting;
  spec.supports.push_back({3, all(DofCode::Fixed), {}});
  return build_seat_model(spec);
}

// The two-bar frame pushed along x by F = 40 kN·t: each bar carries F/2 until the fitting of bar 1 at node 2 (allowable 10 kN,
// factor 1.15) reaches 1.15·F/2 = 10 kN, at F = 17.39 kN (t = 0.4348 s), solved at t = k/100.
TEST(Rupture, FittingBreaksAtItsAllowableAndTheLoadRedistributes) {
  const SeatModel m = two_bar_frame({10e3, 1.15});
  SeatState s = initial_state(m);
  const double EA = kSteel.E * kTube.area;
  int broke_at = 0;
  for (int k = 1; k <= 60; ++k) {
    const double F = 40e3 * k / 100.0;
    Eigen::VectorXd load = zero_load(m);
    add_nodal_load(m, load, 1, {F, 0, 0});
    solve_equilibrium(m, s, k / 100.0, load);
    const bool broken = !s.ruptures.empty();
    if (broken && broke_at == 0) broke_at = k;
    // Intact: both bars share F (each supports F/2); broken: bar 2 alone carries it.
    const double support_1 = broken ? 0.0 : F / 2, support_3 = broken ? F : F / 2;
    EXPECT_NEAR(std::abs(s.reaction(0)), support_1, 1e-6 * F) << k;
    EXPECT_NEAR(std::abs(s.reaction(12)), support_3, 1e-6 * F) << k;
    EXPECT_NEAR(s.node_u_W[1].x(), (broken ? F : F / 2) / EA, 1e-6 * F / EA) << k;
  }
  EXPECT_EQ(broke_at, 44);  // 1.15·17.6/2 = 10.12 kN ≥ 10 kN; at k = 43, 9.89 kN
  ASSERT_EQ(s.ruptures.size(), 1u);
  EXPECT_EQ(s.ruptures[0].cause, RuptureCause::Fitting);
  EXPECT_EQ(s.ruptures[0].end, 1);
  EXPECT_NEAR(s.ruptures[0].value, 1.15 * 17.6e3 / 2, 1e-6 * 17.6e3);
}

// The same frame under displacement control (node 2 driven along x, λ unknown): the load factor
// falls to that of one bar when the fitting breaks, and the limit load is the one it broke at.
TEST(Rupture, DisplacementControlPassesTheRuptureAsALimitPoint) {
  const SeatModel m = two_bar_frame({9.5e3, 1.0});
  SeatState s = initial_state(m);
  const double k_bar = kSteel.E * kTube.area;  // EA/L, L = 1 m
  Eigen::VectorXd unit = zero_load(m);
  add_nodal_load(m, unit, 1, {1.0, 0, 0});
  std::vector<double> targets;
  // Each bar carries 1.25 kN·k: the fitting's 9.5 kN is passed at k = 8 (10 kN; 8.75 at k = 7).
  for (int k = 1; k <= 12; ++k) targets.push_back(k * 1.25e3 / k_bar);
  const LoadPath path = solve_displacement_control(m, s, unit, 6 * 1 + 0, targets);
  ASSERT_EQ(s.ruptures.size(), 1u);
  EXPECT_NEAR(path.limit_load_factor, 20e3, 1e-6 * 20e3);  // 2 bars × 10 kN at k = 8
  EXPECT_TRUE(path.limit_passed);
  for (int k = 0; k < 12; ++k) {
    const double bars = k + 1 < 8 ? 2.0 : 1.0;  // the step that breaks it re-solves with one bar
    EXPECT_NEAR(path.points[k].load_factor, bars * k_bar * targets[k], 1e-6 * 20e3) << k;
  }
}

// A two-element cantilever whose tip element breaks off at its root fitting: the tip node keeps
// its load but has nothing left to carry it to the support, so the quasi-static solver holds it
// (a free DoF without stiffness would make K_T singular) and the support carries nothing.
TEST(Rupture, APieceThatBreaksLooseIsHeldAndLoadsNothing) {
  SeatSpec spec = straight_beam({0, 0, 0}, {1, 0, 0}, 2, kTube, kSteel);
  spec.beams[1].rupture.fitting[0] = FittingLaw{500.0, 1.0};
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  for (int k = 1; k <= 10; ++k) {
    Eigen::VectorXd load = zero_load(m);
    add_nodal_load(m, load, 2, {0, 0, -100.0 * k});
    ASSERT_NO_THROW(solve_equilibrium(m, s, k / 10.0, load)) << k;
  }
  ASSERT_EQ(s.ruptures.size(), 1u);
  EXPECT_NEAR(s.ruptures[0].time, 0.5, 1e-12);  // 500 N at k = 5
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(s.dof_held[6 * 2 + k]) << k;
  EXPECT_FALSE(s.dof_held[6 * 1 + 0]);
  EXPECT_NEAR(s.reaction.head<6>().norm(), 0.0, 1e-9);
}

// The dynamic seat: a 2 kg mass on a steel bar under a suddenly applied 20 kN overshoots to
// twice the static force, so its 30 kN fitting breaks; from the next step on the mass is free and
// accelerates at F/m exactly.
TEST(Rupture, DynamicSeatReleasesTheMassItCarried) {
  SeatSpec spec = straight_beam({0, 0, 0}, {0.5, 0, 0}, 1, kTube, kSteel);
  spec.lump_element_mass = false;
  spec.beams[0].rupture.fitting[1] = FittingLaw{30e3, 1.0};
  spec.masses.push_back({2, 2.0, 1e-3});
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  const double F = 20e3, dt = 0.5 * stable_time_step(m, s);
  Eigen::VectorXd load = zero_load(m);
  add_nodal_load(m, load, 1, {F, 0, 0});
  for (int k = 0; k < 2000 && s.ruptures.empty(); ++k) step_explicit(m, s, dt, load);
  ASSERT_EQ(s.ruptures.size(), 1u);
  EXPECT_GE(s.ruptures[0].value, 30e3);
  EXPECT_LT(s.ruptures[0].value, 2 * F);  // reached on the way up to the overshoot
  // Velocity Verlet: the first half step still takes the acceleration of the state it broke in.
  const double v0 = s.node_v_W[1].x(), a0 = s.node_a_W[1].x(), a_free = F / 2.0;
  for (int k = 1; k <= 10; ++k) {
    step_explicit(m, s, dt, load);
    EXPECT_NEAR(s.node_a_W[1].x(), a_free, 1e-9 * a_free) << k;
    EXPECT_NEAR(s.node_v_W[1].x(), v0 + 0.5 * dt * a0 + (k - 0.5) * dt * a_free, 1e-9 * (std::abs(v0) + a_free * dt)) << k;
  }
}

TEST(Rupture, InvalidLawsAreRejectedNamingTheElement) {
  SeatSpec spec = straight_beam({0, 0, 0}, {1, 0, 0}, 2, kTube, kAluminium);
  spec.beams[1].rupture.strain = -0.1;
  EXPECT_THROW(
      {
        try {
          build_seat_model(spec);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("element 2"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  spec.beams[1].rupture = {};
  spec.beams[1].rupture.fitting[0] = FittingLaw{1000.0, 0.9};
  EXPECT_THROW(build_seat_model(spec), std::invalid_argument);
}

}  // namespace
}  // namespace sim::fe
