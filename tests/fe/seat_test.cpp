// Tests of sim/fe/seat_builder.cpp and the quasi-static seat solve on the CAMI A83-085 seat
// (tests/fe/cami_a83_085_seat.h), plus the builder's error messages.
#include <gtest/gtest.h>

#include "cami_a83_085_seat.h"
#include "fe_test_util.h"
#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"

namespace sim::fe {
namespace {

int node(const SeatModel& m, int id) { return m.node_index(id); }

Eigen::Matrix<double, 6, 1> total_reaction(const SeatModel& m, const SeatState& s) {
  Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
  for (int n = 0; n < m.nnode; ++n) r += support_reaction(m, s, n);
  return r;
}

// Three occupants' loads on the CAMI seat: `down` on each pan (a quarter at each of its nodes),
// `forward` pulled by each lap belt (half at each anchor node).
Eigen::VectorXd occupant_load(const SeatModel& m, double down, double forward) {
  Eigen::VectorXd load = zero_load(m);
  for (int occ = 0; occ < 3; ++occ) {
    for (int id : cami::kPanNodes[occ]) add_nodal_load(m, load, node(m, id), {0, 0, -down / 4});
    for (int id : cami::kBeltNodes[occ]) add_nodal_load(m, load, node(m, id), {forward / 2, 0, 0});
  }
  return load;
}

TEST(CamiSeat, AssemblesWithTheListedSize) {
  const SeatModel m = build_seat_model(cami::seat());
  EXPECT_EQ(m.nnode, 26);
  EXPECT_EQ(m.nbeam + m.nabsorber, 33);
  EXPECT_EQ(m.nabsorber, 2);
  // 156 DoFs less 4 supports × (3 translations + θY) = 140 free.
  EXPECT_EQ(m.free_dof.size(), 140u);
}

TEST(CamiSeat, FloorWarpIsMetAndTheSeatStaysInEquilibrium) {
  const SeatModel m = build_seat_model(cami::seat());
  SeatState s = initial_state(m);
  solve_equilibrium(m, s, 1e-3, zero_load(m));
  EXPECT_DOUBLE_EQ(s.node_u_W[node(m, 9)].z(), -2.68 * kInch);
  // No load: the reactions balance among themselves (global equilibrium of the free structure).
  // Residual tolerance 1e-8 of the reaction level.
  const Eigen::Matrix<double, 6, 1> r = total_reaction(m, s);
  EXPECT_LT(r.head<3>().norm(), 1e-6 * std::max(1.0, s.reaction.norm()));
}

TEST(CamiSeat, CarriesAForwardAndDownwardOccupantLoad) {
  const SeatModel m = build_seat_model(cami::seat());
  SeatState s = initial_state(m);
  solve_equilibrium(m, s, 1e-3, zero_load(m));  // warp first, as in the test
  const Eigen::Vector3d u_warped = s.node_u_W[node(m, 7)];
  // Per occupant: 170 lb down on the pan (4 nodes) and 600 lb forward at the belt nodes.
  Eigen::VectorXd load = zero_load(m);
  for (int occ = 0; occ < 3; ++occ) {
    for (int id : cami::kPanNodes[occ]) add_nodal_load(m, load, node(m, id), {0, 0, -170 * kPoundForce / 4});
    for (int id : cami::kBeltNodes[occ]) add_nodal_load(m, load, node(m, id), {600 * kPoundForce / 2, 0, 0});
  }
  const SolveReport rep = solve_equilibrium(m, s, 2e-3, load);
  EXPECT_GT(rep.substeps, 0);
  // Global force balance: Σ reactions + Σ loads = 0 (residual tolerance 1e-8, so 1e-6 relative).
  const Eigen::Matrix<double, 6, 1> r = total_reaction(m, s);
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  for (int n = 0; n < m.nnode; ++n) applied += load.segment<3>(6 * n);
  EXPECT_LT((r.head<3>() + applied).norm(), 1e-6 * applied.norm());
  // The load moves the seat forward, modestly (< 1 in; the warp itself tilts the seat by ~2 in),
  // and both EAs are in compression below their stroke loads (1800 lb forward in total).
  const Eigen::Vector3d d = s.node_u_W[node(m, 7)] - u_warped;
  EXPECT_GT(d.x(), 0.0);
  EXPECT_LT(d.norm(), 1.0 * kInch);
  for (int a = 0; a < 2; ++a) {
    EXPECT_LT(absorber_force(s, a), 0.0);
    EXPECT_EQ(absorber_stroke(s, a), 0.0);
  }
  // The floor load cells see the vertical load: Σ Fz = 3·170 lb.
  EXPECT_NEAR(r(2), 3 * 170 * kPoundForce, 1e-6 * 3 * 170 * kPoundForce);
}

TEST(CamiSeat, AbsorbersStrokeAtTheirSetLoads) {
  // Without the warp, a forward load at the belt nodes driven by the forward displacement of node 7
  // (displacement control): once both EAs stroke the side frames are linkages, so the load levels
  // off at the EA capacity and only displacement control can follow it.
  cami::Options o;
  o.warp = false;
  const SeatModel m = build_seat_model(cami::seat(o));
  SeatState s = initial_state(m);
  Eigen::VectorXd unit = zero_load(m);
  for (int occ = 0; occ < 3; ++occ)
    for (int id : cami::kBeltNodes[occ]) add_nodal_load(m, unit, node(m, id), {kPoundForce / 2, 0, 0});
  std::vector<double> targets;
  for (int k = 1; k <= 30; ++k) targets.push_back(0.1 * kInch * k);  // 3 in forward
  const LoadPath path = solve_displacement_control(m, s, unit, 6 * node(m, 7) + 0, targets);
  const int aisle = m.absorber_index(cami::kAisleAbsorber), window = m.absorber_index(cami::kWindowAbsorber);
  ASSERT_GT(absorber_stroke(s, aisle), 0.0);
  ASSERT_GT(absorber_stroke(s, window), 0.0);
  // Stroking force on the load–stroke line F_set + h·s exactly (return mapping): round-off only.
  const double h_aisle = cami::kStrokeHardening * m.absorber_law[aisle].stiffness;
  const double h_window = cami::kStrokeHardening * m.absorber_law[window].stiffness;
  EXPECT_NEAR(-absorber_force(s, aisle), 1400 * kPoundForce + h_aisle * absorber_stroke(s, aisle), 1e-6 * 1400 * kPoundForce);
  EXPECT_NEAR(-absorber_force(s, window), 2800 * kPoundForce + h_window * absorber_stroke(s, window), 1e-6 * 2800 * kPoundForce);
  // The 2:1 design: both stroke in the same load range (the stroke ratio is within a factor 3).
  EXPECT_LT(absorber_stroke(s, aisle) / absorber_stroke(s, window), 3.0);
  EXPECT_GT(absorber_stroke(s, aisle) / absorber_stroke(s, window), 1.0 / 3.0);
  // Once both stroke, the seat is a linkage held by the EA hardening (1 % of their elastic slope)
  // and the frame's bending: the forward stiffness falls below 10 % of the initial stiffness.
  const auto& p = path.points;
  const double k_initial = p[0].load_factor / p[0].displacement;
  const double k_final = (p.back().load_factor - p[p.size() - 2].load_factor) /
                         (p.back().displacement - p[p.size() - 2].displacement);
  EXPECT_LT(k_final, 0.1 * k_initial);
  // Force balance: the floor reactions take the 3·λ lb applied forward (λ lb per occupant).
  const double applied = 3 * path.points.back().load_factor * kPoundForce;
  EXPECT_NEAR(-total_reaction(m, s)(0), applied, 1e-6 * applied);
}

TEST(Builder, NamesTheBadElementAndNode) {
  SeatSpec spec = cami::seat();
  spec.beams[11].node_j = 31;  // element 12
  try {
    build_seat_model(spec);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "element 12: node 31 does not exist (nodes 1..26)");
  }
}

TEST(Builder, RejectsBadReferencesAndDuplicates) {
  auto message = [](SeatSpec spec) {
    try {
      build_seat_model(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SeatSpec a = cami::seat();
  a.beams[0].section = 9;
  EXPECT_EQ(message(a), "element 1: section 9 does not exist (sections 1..8)");
  SeatSpec b = cami::seat();
  b.nodes[3].id = 1;
  EXPECT_EQ(message(b), "node 1: duplicate node id 1");
  SeatSpec c = cami::seat();
  c.beams[8].reference_node = 12;  // element 9 runs 3 → 12: reference on the axis
  EXPECT_EQ(message(c), "element 9: reference point lies on the element axis");
  SeatSpec d = cami::seat();
  d.supports[0].prescribed[2] = Table1D{};
  EXPECT_EQ(message(d), "support at node 9: DoF 2 is prescribed but has no table");
  SeatSpec e = cami::seat();
  e.absorbers[0].node_i = 40;
  EXPECT_EQ(message(e), "absorber 21: node 40 does not exist (nodes 1..26)");
}

// The elastic seat (as the CAMI deck runs it) takes the precomputed linear element response; the
// same load history solved through the general section integration ends in the same state.
TEST(CamiSeat, ElasticFastPathFollowsTheGeneralPath) {
  cami::Options elastic;
  elastic.plastic = false;
  const SeatModel fast = build_seat_model(cami::seat(elastic));
  SeatModel general = fast;
  for (const auto& e : fast.beam_elastic) ASSERT_TRUE(e.has_value());
  general.beam_elastic.clear();
  SeatState sf = initial_state(fast), sg = initial_state(general);
  SolveOptions options;
  options.reuse_tangent = true;
  for (int k = 0; k <= 40; ++k) {
    const double t = 1e-3 + 1e-3 * k;
    const double shape = std::sin(kPi * k / 40.0);
    const Eigen::VectorXd load = occupant_load(fast, 400 * kPoundForce * shape, 1500 * kPoundForce * shape);
    solve_equilibrium(fast, sf, t, load, options);
    solve_equilibrium(general, sg, t, load, options);
  }
  // The iterates differ by round-off, and so do the converged states (measured: 2e-16 m of 0.25 m);
  // 1e-10 allows for a Newton path that takes one more or one fewer iteration.
  double u_scale = 0.0, u_diff = 0.0;
  for (int n = 0; n < fast.nnode; ++n) {
    u_scale = std::max(u_scale, sg.node_u_W[n].norm());
    u_diff = std::max(u_diff, (sf.node_u_W[n] - sg.node_u_W[n]).norm());
  }
  EXPECT_GT(u_scale, 1e-3);
  EXPECT_LT(u_diff, 1e-10 * u_scale);
  for (int e = 0; e < fast.nbeam; ++e) {
    const BeamResult &a = sf.beam_result[e], &b = sg.beam_result[e];
    EXPECT_NEAR(a.peak_stress, b.peak_stress, 1e-9 * b.peak_stress + 1.0) << "element " << fast.beam_id[e];
    EXPECT_LT((a.end_i_E - b.end_i_E).norm(), 1e-9 * b.end_i_E.norm() + 1e-6) << "element " << fast.beam_id[e];
  }
  EXPECT_NEAR(sf.absorber_stroke[0] + sf.absorber_stroke[1], sg.absorber_stroke[0] + sg.absorber_stroke[1], 1e-9);
}

}  // namespace
}  // namespace sim::fe

namespace sim::fe {
namespace {

// The coupling pattern: warp, then 300 quasi-static steps of 1 ms under a 9 G-like belt and pan
// load history (half sine to 1,800 lb per place forward), as the occupant loop will call it.
TEST(CamiSeat, FollowsAnOccupantLoadHistoryStepByStep) {
  const SeatModel m = build_seat_model(cami::seat());
  SeatState s = initial_state(m);
  solve_equilibrium(m, s, 1e-3, zero_load(m));
  SolveOptions options;
  options.reuse_tangent = true;
  double previous_stroke = 0.0;
  for (int k = 1; k <= 300; ++k) {
    const double t = 1e-3 + 1e-3 * k;
    const double shape = std::sin(kPi * k / 300.0);
    const Eigen::VectorXd load = occupant_load(m, 400 * kPoundForce * shape, 1800 * kPoundForce * shape);
    ASSERT_NO_THROW(solve_equilibrium(m, s, t, load, options)) << "step " << k;
    const double stroke = absorber_stroke(s, 0) + absorber_stroke(s, 1);
    ASSERT_GE(stroke, previous_stroke);  // strokes never shrink (rigid-plastic)
    previous_stroke = stroke;
    // Force balance of the floor load cells every step. The residual tolerance is 1e-8 of the
    // larger of the load and the internal forces (the warp leaves reactions of several kN), so
    // 1e-6 of that scale.
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();
    for (int n = 0; n < m.nnode; ++n) applied += load.segment<3>(6 * n);
    const double scale = std::max(applied.norm(), s.reaction.norm());
    ASSERT_LT((total_reaction(m, s).head<3>() + applied).norm(), 1e-6 * scale);
  }
  EXPECT_GT(previous_stroke, 0.0);  // 5,400 lb forward exceeds the EA capacity
}

}  // namespace
}  // namespace sim::fe
