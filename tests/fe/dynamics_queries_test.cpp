// Tests of sim/fe/dynamic_solver.cpp, sim/fe/queries.cpp (centre line, offsets through the
// element) and solver options (modified Newton, determinism).
#include <cmath>

#include <gtest/gtest.h>

#include "cami_a83_085_seat.h"
#include "fe_test_util.h"
#include "sim/core/units.h"
#include "sim/fe/assembly.h"
#include "sim/fe/dynamic_solver.h"
#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"

namespace sim::fe {
namespace {

const Material kSteel = elastic_material(200e9, 0.3, 7850);
const Section kTube = round_tube(0.05, 0.003);

TEST(Dynamics, TipMassCantileverOscillatesAtTheTwoDofFrequency) {
  // One massless element (density 0) with a tip mass m and rotary inertia J: the exact frequency
  // of the 2-DoF system [[12, −6L],[−6L, 4L²]]·EI/L³ with M = diag(m, J).
  const double L = 0.5, mass = 2.0, J = 1e-3;
  const Material massless = elastic_material(200e9, 0.3, 0.0);
  SeatSpec spec = testing::straight_beam({0, 0, 0}, {L, 0, 0}, 1, kTube, massless);
  spec.masses.push_back({2, mass, J});
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  const double EI = massless.E * kTube.Iz;
  const double a = 12 * EI / (L * L * L) / mass, b = 4 * EI / L / J, c = 6 * EI / (L * L);
  const double cross = c * c / (mass * J);
  const double omega2 = 0.5 * (a + b) - std::sqrt(0.25 * (a - b) * (a - b) + cross);  // lower eigenvalue
  const double period = 2 * kPi / std::sqrt(omega2);
  // Initial tip velocity along W z, small amplitude (linear).
  s.node_v_W[1] = Eigen::Vector3d(0, 0, 1e-3);
  const double dt = stable_time_step(m, s);
  ASSERT_GT(dt, 0.0);
  ASSERT_LT(dt, 0.1 * period);
  // Zero crossings of the tip velocity give the period.
  std::vector<double> crossings;
  double previous = s.node_v_W[1].z();
  const Eigen::VectorXd load = zero_load(m);
  while (s.time < 3.2 * period) {
    step_explicit(m, s, dt, load);
    const double v = s.node_v_W[1].z();
    if ((previous > 0) != (v > 0)) crossings.push_back(s.time - dt * v / (v - previous));
    previous = v;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double measured = (crossings[4] - crossings[0]) / 2.0;
  // Central difference: period error ≈ (ω·dt)²/24, well below 1e-3 here; the crossing
  // interpolation is second order. 0.5 % leaves margin.
  EXPECT_NEAR(measured, period, 0.005 * period);
}

// The stable step of a mass on a stroking flat-plateau absorber (issue 16 item 3): its tangent is 0,
// but the absorber unloads along its elastic slope k at any step, so the bound is that of the
// elastic spring, 0.8·2/ω with ω² = k/m (Gershgorin is exact for one DoF). It was +∞, and the
// dynamic seat took no substeps.
TEST(Dynamics, StableStepOfAStrokingFlatAbsorberIsItsElasticOne) {
  const double k = 1e9, mass = 83.0, F = 8902.0;
  SeatSpec spec;
  spec.nodes = {{1, {0, 0, 0}}, {2, {0, 0, 0.3}}};
  spec.absorbers.push_back({1, 1, 2, fixed_load_absorber(F, k)});
  spec.supports.push_back({1, testing::all(DofCode::Fixed), {}});
  SupportSpec slider{2, testing::all(DofCode::Fixed), {}};
  slider.code[2] = DofCode::Free;
  spec.supports.push_back(slider);
  spec.masses.push_back({2, mass, 0.0});
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  const double elastic = 0.8 * 2.0 / std::sqrt(k / mass);
  EXPECT_NEAR(stable_time_step(m, s), elastic, 1e-12 * elastic);
  Eigen::VectorXd crush = Eigen::VectorXd::Zero(m.ndof());
  crush(6 + 2) = -0.01;  // 10 mm: 1,100× the elastic range F/k
  apply_increment(m, s, crush);
  assemble(m, s, true);
  commit(m, s, s.time);
  ASSERT_GT(absorber_stroke(s, 0), 0.0099);
  // Compressed a little further than the committed stroke, as within an explicit step: stroking,
  // tangent 0 (exactly at the committed configuration round-off decides between k and 0).
  crush(6 + 2) = -1e-6;
  apply_increment(m, s, crush);
  assemble(m, s, true);
  ASSERT_GT(s.ws.absorber_trial[0], absorber_stroke(s, 0));
  EXPECT_NEAR(stable_time_step(m, s), elastic, 1e-12 * elastic);
}

// A yielded beam unloads elastically too: the stable step of a cantilever with its root section
// fully plastic is the elastic cantilever's at the same configuration (the geometric terms of the
// two differ by the forces, ~1e-6 here), not the larger one of its plastic tangent.
TEST(Dynamics, StableStepOfAYieldedBeamIsItsElasticOne) {
  const double L = 0.5, sy = 250e6;
  const Material plastic = trilinear_material(200e9, 0.3, 7850, sy, 0.0);
  SeatSpec spec = testing::straight_beam({0, 0, 0}, {L, 0, 0}, 1, kTube, plastic);
  spec.local_buckling = false;
  spec.masses.push_back({2, 2.0, 1e-3});
  const SeatModel m = build_seat_model(spec);
  SeatSpec elastic_spec = spec;
  elastic_spec.materials[0].material = elastic_material(200e9, 0.3, 7850);
  const SeatModel m_elastic = build_seat_model(elastic_spec);
  SeatState s = initial_state(m);
  Eigen::VectorXd ref = zero_load(m);
  add_nodal_load(m, ref, 1, {0, 0, -1.0});
  const double tip_at_yield = sy * kTube.Iy / 0.025 * L * L / (3 * plastic.E * kTube.Iy);  // P_y·L³/3EI
  solve_displacement_control(m, s, ref, 6 + 2, {-2 * tip_at_yield, -5 * tip_at_yield});
  ASSERT_GT(beam_result(s, 0).peak_plastic_strain, 0.0);
  SeatState same = initial_state(m_elastic);
  same.node_u_W = s.node_u_W;
  same.node_R_W = s.node_R_W;
  const double dt_elastic = stable_time_step(m_elastic, same);
  EXPECT_NEAR(stable_time_step(m, s), dt_elastic, 1e-4 * dt_elastic);
}

TEST(Queries, CentreLineFollowsTheHermiteCubicOfATipLoad) {
  const double L = 1.0, P = 100.0;
  const SeatModel m = build_seat_model(testing::straight_beam({0, 0, 0}, {L, 0, 0}, 1, kTube, kSteel));
  SeatState s = initial_state(m);
  Eigen::VectorXd load = zero_load(m);
  add_nodal_load(m, load, 1, {0, 0, -P});
  solve_equilibrium(m, s, 0.0, load);
  const std::vector<Eigen::Vector3d> line = beam_centre_line(m, s, 0, 4);
  ASSERT_EQ(line.size(), 5u);
  EXPECT_LT((line.front() - node_position(m, s, 0)).norm(), 1e-15);
  EXPECT_LT((line.back() - node_position(m, s, 1)).norm(), 1e-15);
  // w(x) = P·x²·(3L − x)/(6EI) at x = L/2: exact for a cubic (tolerance: geometric effect of a
  // tip deflection L/1800, ~1e-6 relative).
  const double EI = kSteel.E * kTube.Iy, x = 0.5 * L;
  EXPECT_NEAR(line[2].z(), -P * x * x * (3 * L - x) / (6 * EI), 1e-5 * P * x * x * (3 * L - x) / (6 * EI));
}

TEST(Offsets, RigidArmAddsItsMomentAndRotation) {
  // Element from x = 0 to L, its tip node at L + b joined by a rigid arm: a load P at the node gives
  // the element end P and P·b; the node moves δ_end + θ_end·b.
  const double L = 1.0, b = 0.2, P = 100.0;
  SeatSpec spec = testing::straight_beam({0, 0, 0}, {L + b, 0, 0}, 1, kTube, kSteel);
  spec.beams[0].offset_j_W = Eigen::Vector3d(-b, 0, 0);
  const SeatModel m = build_seat_model(spec);
  EXPECT_NEAR(m.beam_length0[0], L, 1e-15);
  SeatState s = initial_state(m);
  Eigen::VectorXd load = zero_load(m);
  add_nodal_load(m, load, 1, {0, 0, -P});
  solve_equilibrium(m, s, 0.0, load);
  const double EI = kSteel.E * kTube.Iy;
  const double delta_end = P * L * L * L / (3 * EI) + P * b * L * L / (2 * EI);
  const double theta_end = P * L * L / (2 * EI) + P * b * L / EI;
  // Linear theory at a deflection of L/1500: geometric effects ~1e-6.
  EXPECT_NEAR(-s.node_u_W[1].z(), delta_end + theta_end * b, 1e-5 * (delta_end + theta_end * b));
}

TEST(Solver, ModifiedNewtonGivesTheSameEquilibrium) {
  // Elastic seat (geometric nonlinearity only): the equilibrium is path independent, so both
  // iterations must land on it whatever substeps they take. (With plasticity and the explicit
  // buckling update the answer depends on the substeps, legitimately.)
  cami::Options elastic;
  elastic.plastic = false;
  const SeatModel m = build_seat_model(cami::seat(elastic));
  SeatState full = initial_state(m), modified = initial_state(m);
  SolveOptions reuse;
  reuse.reuse_tangent = true;
  Eigen::VectorXd load = zero_load(m);
  for (int id : cami::kBeltNodes[1]) add_nodal_load(m, load, m.node_index(id), {2000.0, 0, -500.0});
  for (int k = 1; k <= 5; ++k) {
    solve_equilibrium(m, full, 1e-3 * k, load * (k / 5.0));
    solve_equilibrium(m, modified, 1e-3 * k, load * (k / 5.0), reuse);
  }
  // Both converge to the residual tolerance 1e-8 of the force scale; the soft modes of the seat
  // (rear-leg feet, ~1e-3 of its typical stiffness) amplify that to ~1e-6 in displacement, so the
  // two answers agree to 1e-5 relative.
  for (int n = 0; n < m.nnode; ++n)
    EXPECT_LT((full.node_u_W[n] - modified.node_u_W[n]).norm(), 1e-5 * full.node_u_W[n].norm() + 1e-10);
  EXPECT_LT(modified.tangent_factorisations, full.tangent_factorisations);
}

TEST(Solver, IsDeterministic) {
  const SeatModel m = build_seat_model(cami::seat());
  Eigen::VectorXd load = zero_load(m);
  for (int id : cami::kBeltNodes[0]) add_nodal_load(m, load, m.node_index(id), {3000.0, 0, 0});
  SeatState a = initial_state(m), b = initial_state(m);
  solve_equilibrium(m, a, 1e-3, load);
  solve_equilibrium(m, b, 1e-3, load);
  for (int n = 0; n < m.nnode; ++n) EXPECT_EQ(a.node_u_W[n], b.node_u_W[n]);  // bit-identical
  EXPECT_EQ(a.reaction, b.reaction);
}

TEST(FloorWarp, PitchAboutTheRearFittingMovesTheFrontFittingDown) {
  // 10° pitch (25.562 test 2) about the rear aisle fitting (node 13) moves node 9, 15.21 in ahead,
  // down by 15.21·sin 10° = 2.64 in (the listing's 2.68 in is 15.21·tan 10°, X held).
  const Eigen::Vector3d rear(0, -14.06 * kInch, 0), front(15.21 * kInch, -14.06 * kInch, 0);
  const Eigen::Vector3d d = floor_warp_displacement(front, rear, Eigen::Vector3d::UnitY(), 10 * kDegree);
  EXPECT_NEAR(d.z(), -15.21 * kInch * std::sin(10 * kDegree), 1e-12);
  EXPECT_NEAR(d.x(), 15.21 * kInch * (std::cos(10 * kDegree) - 1), 1e-12);
  const Table1D ramp = ramp_table(-2.68 * kInch, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(ramp(0.05), -1.34 * kInch);
  EXPECT_DOUBLE_EQ(ramp(1.0), -2.68 * kInch);
}

}  // namespace
}  // namespace sim::fe

#include "sim/fe/coupling.h"

namespace sim::fe {
namespace {

TEST(Coupling, QuadForceKeepsItsResultantAndMoment) {
  const SeatModel m = build_seat_model(cami::seat());
  const SeatState s = initial_state(m);
  const Quad pan = {m.node_index(7), m.node_index(16), m.node_index(5), m.node_index(14)};  // centre place
  const Eigen::Vector3d p = quad_point(m, s, pan, 0.3, 0.6);
  const Eigen::Vector2d x = quad_coordinates(m, s, pan, p);
  EXPECT_NEAR(x(0), 0.3, 1e-10);
  EXPECT_NEAR(x(1), 0.6, 1e-10);
  Eigen::VectorXd load = zero_load(m);
  const Eigen::Vector3d F(100.0, -20.0, -700.0);
  add_force_on_quad(m, s, pan, p, F, load);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int n = 0; n < m.nnode; ++n) {
    sum += load.segment<3>(6 * n);
    moment += node_position(m, s, n).cross(load.segment<3>(6 * n));
  }
  EXPECT_LT((sum - F).norm(), 1e-12 * F.norm());
  // The pan quad is a parallelogram (same X, Z pattern at both Y): the moment is kept exactly.
  EXPECT_LT((moment - p.cross(F)).norm(), 1e-9 * F.norm());
}

TEST(Snapshot, BeamsAndAbsorbersAreDrawn) {
  const SeatModel m = build_seat_model(cami::seat());
  const SeatState s = initial_state(m);
  const std::vector<SnapBeam> beams = snapshot_beams(m, s);
  ASSERT_EQ(beams.size(), 33u);
  EXPECT_EQ(beams.back().is_absorber, true);
  EXPECT_EQ(beams.front().centerline_W.size(), 9u);
}

}  // namespace
}  // namespace sim::fe

namespace sim::fe {
namespace {

TEST(Dynamics, DampedResponseSettlesOnTheStaticSolution) {
  // Cantilever of 4 elements with its own mass under a suddenly applied tip load and mass-
  // proportional damping: the explicit solution must come to rest at the static deflection.
  const double L = 1.0, P = 100.0;
  const SeatModel m = build_seat_model(testing::straight_beam({0, 0, 0}, {L, 0, 0}, 4, kTube, kSteel));
  SeatState dynamic = initial_state(m), statics = initial_state(m);
  Eigen::VectorXd load = zero_load(m);
  add_nodal_load(m, load, 4, {0, 0, -P});
  solve_equilibrium(m, statics, 0.0, load);
  const double dt = stable_time_step(m, dynamic);
  // Fundamental frequency ≈ 3.52·√(EI/(ρA·L⁴)) ≈ 280 rad/s; damping 100 1/s decays it by e⁻⁵⁰ in 1 s.
  for (double t = 0.0; t < 1.0; t += dt) step_explicit(m, dynamic, dt, load, 100.0);
  // At rest on the static answer to 1e-4 (the remaining transient of the higher modes is smaller).
  EXPECT_NEAR(dynamic.node_u_W[4].z(), statics.node_u_W[4].z(), 1e-4 * std::abs(statics.node_u_W[4].z()));
  EXPECT_LT(dynamic.node_v_W[4].norm(), 1e-6);
}

}  // namespace
}  // namespace sim::fe

namespace sim::fe {
namespace {

// A warped pan (one corner lifted and pushed) and points off it: the coordinates are those of
// the nearest point of the bilinear surface, Jᵀ·r = 0.
TEST(Coupling, QuadCoordinatesOfAPointOffAWarpedQuadAreStationary) {
  const SeatModel m = build_seat_model(cami::seat());
  SeatState s = initial_state(m);
  const Quad pan = {m.node_index(7), m.node_index(16), m.node_index(5), m.node_index(14)};
  s.node_u_W[pan[3]] = Eigen::Vector3d(0.02, -0.01, 0.08);
  for (const Eigen::Vector3d& off : {Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d(0.03, 0.02, -0.2)}) {
    const Eigen::Vector3d p = quad_point(m, s, pan, 0.7, 0.35) + off;
    const Eigen::Vector2d x = quad_coordinates(m, s, pan, p);
    const Eigen::Vector3d r = quad_point(m, s, pan, x(0), x(1)) - p;
    const double h = 1e-6;
    const Eigen::Vector3d d_xi = (quad_point(m, s, pan, x(0) + h, x(1)) - quad_point(m, s, pan, x(0) - h, x(1))) / (2 * h);
    const Eigen::Vector3d d_eta = (quad_point(m, s, pan, x(0), x(1) + h) - quad_point(m, s, pan, x(0), x(1) - h)) / (2 * h);
    // Bilinear: central differences are exact up to round-off (~1e-10 of the 0.5 m edges).
    EXPECT_LT(std::abs(r.dot(d_xi)), 1e-10) << off.transpose();
    EXPECT_LT(std::abs(r.dot(d_eta)), 1e-10) << off.transpose();
    EXPECT_GT(x(0), 0.0);
    EXPECT_LT(x(0), 1.0);
  }
}

}  // namespace
}  // namespace sim::fe
