// Tests of sim/fe/absorber.cpp and of the absorber element in sim/fe/assembly.cpp.
#include "sim/fe/absorber.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "fe_test_util.h"
#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"

namespace sim::fe {
namespace {

TEST(AbsorberLaw, StrokesAtTheSetLoadAndUnloadsElastically) {
  const double F = 8899.48, k = 11682933.7;  // the idealised crash tube of the helicopter-seat digest (2.1)
  const AbsorberLaw law = fixed_load_absorber(F, k);
  double stroke = 0.0;
  // Elastic loading up to the cutoff deflection F/k = 0.762 mm.
  AbsorberResponse r = absorber_response(law, -0.5 * F / k, stroke);
  EXPECT_NEAR(r.force, -0.5 * F, 1e-9 * F);
  EXPECT_DOUBLE_EQ(r.tangent, k);
  // Crushing: the force stays at F, the stroke is the deformation beyond the cutoff.
  for (double delta : {-0.001, -0.05, -0.2}) {
    r = absorber_response(law, delta, stroke);
    EXPECT_NEAR(r.force, -F, 1e-9 * F);
    EXPECT_NEAR(r.stroke, -delta - F / k, 1e-12);
    EXPECT_DOUBLE_EQ(r.tangent, 0.0);
    stroke = r.stroke;
  }
  // Unloading: slope k from the crushed state, zero force at δ = −stroke, then elastic in tension.
  r = absorber_response(law, -0.2 + 0.5 * F / k, stroke);
  EXPECT_NEAR(r.force, -0.5 * F, 1e-9 * F);
  EXPECT_NEAR(absorber_response(law, -stroke, stroke).force, 0.0, 1e-9 * F);
  EXPECT_GT(absorber_response(law, -stroke + 1e-4, stroke).force, 0.0);
}

TEST(AbsorberLaw, FollowsALoadStrokeTable) {
  AbsorberLaw law;
  law.stiffness = 1e6;
  law.crush_force = Table1D({0.0, 0.01, 0.05}, {1000.0, 3000.0, 3000.0});  // rising, then flat
  validate(law);
  // On the rising segment h = 2e5 N/m: F = 1000 + h·s with k·(−δ − s) = F.
  const double delta = -0.01;
  const AbsorberResponse r = absorber_response(law, delta, 0.0);
  const double h = 2e5, s = (-law.stiffness * delta - 1000.0) / (law.stiffness + h);
  ASSERT_LT(s, 0.01);
  EXPECT_NEAR(r.stroke, s, 1e-12);
  EXPECT_NEAR(r.force, -(1000.0 + h * s), 1e-6);
  EXPECT_NEAR(r.tangent, law.stiffness * h / (law.stiffness + h), 1e-6);
  // Beyond the knee (return crosses into the flat segment) and beyond the table (held).
  EXPECT_NEAR(absorber_response(law, -0.2, 0.0).force, -3000.0, 1e-6);
  EXPECT_NEAR(absorber_response(law, -0.2, 0.0).stroke, 0.2 - 3000.0 / law.stiffness, 1e-12);
}

TEST(AbsorberLaw, RejectsBadTables) {
  AbsorberLaw law = fixed_load_absorber(1000.0, 1e6);
  law.stiffness = 0.0;
  EXPECT_THROW(validate(law), std::invalid_argument);
  law = fixed_load_absorber(1000.0, 1e6);
  law.crush_force = Table1D({0.1, 0.2}, {1000.0, 1000.0});
  EXPECT_THROW(validate(law), std::invalid_argument);
}

// Closed form of an absorber stroking on F_c(s) = F0 + h·s up to s_max, then bottomed, as a
// function of the compression c = −δ on first loading: elastic k·c to F0/k, then on the crush line
// with s = (k·c − F0)/(k + h), then elastic again, F = k·(c − s_max), beyond
// c_b = s_max + (F0 + h·s_max)/k.
struct HardeningTube {
  double F0, h, k, s_max;
  double stroke(double c) const { return std::clamp((k * c - F0) / (k + h), 0.0, s_max); }
  double compression_force(double c) const { return k * (c - stroke(c)); }
  double bottoming_compression() const { return s_max + (F0 + h * s_max) / k; }
  AbsorberLaw law() const {
    AbsorberLaw l;
    l.stiffness = k;
    l.crush_force = Table1D({0.0, 1.0}, {F0, F0 + h}, Table1D::Outside::Linear);  // as seat_coupling builds it
    l.max_stroke = s_max;
    validate(l);
    return l;
  }
};

TEST(AbsorberLaw, BottomsAtMaxStrokeThenStiffensAtTheElasticSlope) {
  const HardeningTube tube{8899.48, 0.01 * 11682933.7, 11682933.7, 0.254};  // helicopter-seat digest 2.1, 10 in
  const AbsorberLaw law = tube.law();
  const double c_b = tube.bottoming_compression();
  double stroke = 0.0;
  // First loading through the three regimes, committing every point (a monotone path).
  for (double c : {0.5 * tube.F0 / tube.k, 0.1, 0.25, c_b - 1e-6, c_b + 1e-6, c_b + 0.002}) {
    const AbsorberResponse r = absorber_response(law, -c, stroke);
    // Round-off of k·c (c ≤ 0.26 m, k ~ 1e7): 1e-9 relative to the force is ample.
    EXPECT_NEAR(-r.force, tube.compression_force(c), 1e-9 * tube.compression_force(c)) << "c = " << c;
    EXPECT_NEAR(r.stroke, tube.stroke(c), 1e-12) << "c = " << c;
    EXPECT_EQ(r.bottomed, c > c_b) << "c = " << c;
    const double expected_tangent = c < tube.F0 / tube.k || c > c_b ? tube.k : tube.k * tube.h / (tube.k + tube.h);
    EXPECT_NEAR(r.tangent, expected_tangent, 1e-9 * tube.k) << "c = " << c;
    stroke = r.stroke;
  }
  EXPECT_EQ(stroke, tube.s_max);  // stops exactly at s_max
  // Bottomed: compression is elastic at k from the bottoming point (the force is continuous there),
  // unloading too, with the stroke held at s_max; it never strokes again.
  const double F_b = tube.F0 + tube.h * tube.s_max;
  for (double c : {c_b + 0.01, c_b, c_b - 0.5 * F_b / tube.k, tube.s_max, tube.s_max - 1e-4}) {
    const AbsorberResponse r = absorber_response(law, -c, stroke);
    EXPECT_NEAR(r.force, -tube.k * (c - tube.s_max), 1e-9 * F_b) << "c = " << c;
    EXPECT_DOUBLE_EQ(r.tangent, tube.k);
    EXPECT_EQ(r.stroke, tube.s_max);
    EXPECT_TRUE(r.bottomed);
  }
  validate(law);
  AbsorberLaw bad = law;
  bad.max_stroke = 0.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

// The algorithmic tangent is dF/dδ of the return mapping on each side of the onset and of the
// bottoming (central differences; the kinks themselves are left out by the step).
TEST(AbsorberLaw, TangentMatchesFiniteDifferencesThroughBottoming) {
  const HardeningTube tube{1000.0, 2e4, 1e6, 0.02};
  const AbsorberLaw law = tube.law();
  const double c_b = tube.bottoming_compression(), eps = 1e-8;
  for (double committed : {0.0, 0.01}) {
    for (double c : {0.0005, 0.005, 0.015, c_b - 1e-4, c_b + 1e-4, c_b + 0.01}) {
      if (tube.stroke(c) < committed) continue;  // not on the path from this committed stroke
      const double fd = (absorber_response(law, -c + eps, committed).force -
                         absorber_response(law, -c - eps, committed).force) / (2 * eps);
      // Piecewise linear: the difference quotient is exact up to round-off of F / eps ~ 1e-16·F/1e-8.
      EXPECT_NEAR(absorber_response(law, -c, committed).tangent, fd, 1e-5 * tube.k) << "c = " << c;
    }
  }
}

TEST(AbsorberLaw, TabulatedCurveBottomsInsideASegment) {
  AbsorberLaw law;
  law.stiffness = 1e6;
  law.crush_force = Table1D({0.0, 0.01, 0.05}, {1000.0, 3000.0, 3000.0});  // rising, then flat
  for (double s_max : {0.005, 0.03}) {  // bottoms on the rising and on the flat segment
    law.max_stroke = s_max;
    validate(law);
    const double F_b = law.crush_force(s_max), c_b = s_max + F_b / law.stiffness;
    // Just before bottoming the force is on the curve; beyond it rises with slope k from F_b.
    AbsorberResponse r = absorber_response(law, -(c_b - 1e-6), 0.0);
    EXPECT_FALSE(r.bottomed);
    EXPECT_NEAR(-r.force, law.crush_force(r.stroke), 1e-9 * F_b);
    for (double extra : {1e-6, 1e-3, 0.02}) {
      r = absorber_response(law, -(c_b + extra), 0.0);
      EXPECT_TRUE(r.bottomed);
      EXPECT_EQ(r.stroke, s_max);
      EXPECT_NEAR(-r.force, F_b + law.stiffness * extra, 1e-9 * (F_b + law.stiffness * extra));
      EXPECT_DOUBLE_EQ(r.tangent, law.stiffness);
    }
  }
}

// An absorber in parallel with an elastic beam, pushed axially by displacement control: the
// reaction is k_beam·u plus the absorber's set load once it strokes.
TEST(AbsorberElement, StrokesAtItsSetLoadInAStructure) {
  const double L = 0.4, F_set = 5000.0;
  const Material steel = elastic_material(200e9, 0.3, 7850);
  const Section rod = solid_round(0.004);
  SeatSpec spec = testing::straight_beam({0, 0, 0}, {L, 0, 0}, 1, rod, steel);
  spec.absorbers.push_back({1, 1, 2, fixed_load_absorber(F_set, 5e7)});
  spec.supports.push_back({2, {DofCode::Free, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed}, {}});
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  Eigen::VectorXd ref = zero_load(m);
  add_nodal_load(m, ref, 1, {-1.0, 0, 0});
  const double u = -0.002;  // 2 mm of shortening, 20× the absorber's elastic range
  const LoadPath path = solve_displacement_control(m, s, ref, 6 * 1 + 0, {u / 4, u / 2, u});
  const double k_beam = steel.E * rod.area / L;
  // Exact for the linear beam: the geometric change of a 0.5 % shortening is ~0.5 % of the beam part.
  EXPECT_NEAR(path.points.back().load_factor, k_beam * -u + F_set, 0.005 * k_beam * -u + 1e-6 * F_set);
  EXPECT_NEAR(absorber_force(s, 0), -F_set, 1e-9 * F_set);
  EXPECT_NEAR(absorber_stroke(s, 0), -u - F_set / 5e7, 1e-12);
}

// One absorber element between a fixed node and a node whose axial motion is prescribed against
// time: a compression path past bottoming, then unloading. Returns (δ, F, stroke) at each step.
struct PathSample {
  double deformation, force, stroke, reaction;
  bool bottomed;
};
std::vector<PathSample> drive_single_absorber(const AbsorberLaw& law, const std::vector<double>& deformations) {
  const double L = 0.5;
  SeatSpec spec;
  spec.nodes = {{1, {0, 0, 0}}, {2, {L, 0, 0}}};
  spec.absorbers.push_back({1, 1, 2, law});
  spec.supports.push_back({1, testing::all(DofCode::Fixed), {}});
  SupportSpec driven{2, testing::all(DofCode::Fixed), {}};
  driven.code[0] = DofCode::Prescribed;
  std::vector<double> times;
  for (size_t k = 0; k < deformations.size(); ++k) times.push_back(static_cast<double>(k + 1));
  driven.prescribed[0] = Table1D(times, deformations);
  spec.supports.push_back(driven);
  const SeatModel m = build_seat_model(spec);
  SeatState s = initial_state(m);
  std::vector<PathSample> path;
  for (double t : times) {
    solve_equilibrium(m, s, t, zero_load(m));
    path.push_back({s.node_u_W[1].x(), absorber_force(s, 0), absorber_stroke(s, 0), support_reaction(m, s, 1)(0),
                    absorber_bottomed(m, s, 0)});
  }
  return path;
}

// Work done on the element along the path, trapezoid rule: exact when the force is linear between
// samples (every kink of the law is a sample below).
double work_done(const std::vector<PathSample>& path) {
  double W = 0.0, previous_d = 0.0, previous_F = 0.0;
  for (const PathSample& p : path) {
    W += 0.5 * (p.force + previous_F) * (p.deformation - previous_d);
    previous_d = p.deformation;
    previous_F = p.force;
  }
  return W;
}

TEST(AbsorberElement, BottomsUnderPrescribedCompressionAndUnloadsElastically) {
  const HardeningTube tube{5000.0, 2e4, 2e6, 0.05};  // 5 kN tube, 1 % hardening, 50 mm of stroke
  const double c_y = tube.F0 / tube.k, c_b = tube.bottoming_compression(), c_end = c_b + 0.004;
  // Loading: elastic, the onset, stroking, bottoming, 4 mm beyond; then unloading to zero force and
  // 1 mm into tension (elastic, stiff link).
  const double F_end = tube.k * (c_end - tube.s_max);
  const std::vector<double> c_path = {0.5 * c_y, c_y, 0.02, 0.04, c_b, c_b + 0.002, c_end,
                                      c_end - 0.5 * F_end / tube.k, tube.s_max, tube.s_max - 0.001};
  std::vector<double> deformations;
  for (double c : c_path) deformations.push_back(-c);
  const std::vector<PathSample> path = drive_single_absorber(tube.law(), deformations);
  const double F_b = tube.F0 + tube.h * tube.s_max;
  for (size_t k = 0; k < path.size(); ++k) {
    const PathSample& p = path[k];
    const double c = c_path[k];
    ASSERT_NEAR(p.deformation, -c, 1e-15);
    const bool unloading = k > 6;
    const double expected = unloading ? tube.k * (c - tube.s_max) : tube.compression_force(c);
    // Round-off of the chord length (0.5 m) resolved to ~1e-16 m times k: ~1e-9 N; 1e-9·F_b margin.
    EXPECT_NEAR(-p.force, expected, 1e-9 * F_b) << "step " << k;
    EXPECT_NEAR(p.reaction, p.force, 1e-9 * F_b) << "step " << k;  // the support holds the element's force
    EXPECT_NEAR(p.stroke, unloading ? tube.s_max : tube.stroke(c), 1e-12) << "step " << k;
    if (c == c_b) continue;  // exactly at the kink, round-off decides whether it has bottomed yet
    EXPECT_EQ(p.bottomed, unloading || c > c_b) << "step " << k;
    if (p.bottomed) EXPECT_EQ(p.stroke, tube.s_max) << "step " << k;
  }
  // Regime slopes: k before the onset, k·h/(k + h) on the crush line, k after bottoming and on unloading.
  auto slope = [&](size_t a, size_t b) { return (path[b].force - path[a].force) / (path[b].deformation - path[a].deformation); };
  EXPECT_NEAR(slope(0, 1), tube.k, 1e-6 * tube.k);
  EXPECT_NEAR(slope(2, 3), tube.k * tube.h / (tube.k + tube.h), 1e-6 * tube.k);
  EXPECT_NEAR(slope(5, 6), tube.k, 1e-6 * tube.k);
  EXPECT_NEAR(slope(6, 8), tube.k, 1e-6 * tube.k);
  EXPECT_GT(path.back().force, 0.0);  // in tension after unloading past zero
  // Energy: the work done up to the end of loading is the area under the crush line plus the
  // elastic energy F²/(2k); back at zero force only the dissipated area F0·s_max + h·s_max²/2 is left.
  const double dissipated = tube.F0 * tube.s_max + 0.5 * tube.h * tube.s_max * tube.s_max;
  const std::vector<PathSample> loading(path.begin(), path.begin() + 7);
  EXPECT_NEAR(work_done(loading), dissipated + F_end * F_end / (2 * tube.k), 1e-9 * dissipated);
  const std::vector<PathSample> to_zero(path.begin(), path.begin() + 9);
  EXPECT_NEAR(work_done(to_zero), dissipated, 1e-9 * dissipated);
}

TEST(AbsorberElement, TabulatedCurveBottomsUnderPrescribedCompression) {
  AbsorberLaw law;
  law.stiffness = 1e6;
  law.crush_force = Table1D({0.0, 0.01, 0.05}, {1000.0, 3000.0, 3000.0});
  law.max_stroke = 0.03;
  const double F_b = 3000.0, c_b = law.max_stroke + F_b / law.stiffness;
  // Kinks: onset at 1 mm, knee of the table at s = 0.01 (c = 0.013), bottoming at c_b.
  const std::vector<double> c_path = {0.001, 0.013, 0.02, c_b, c_b + 0.001, law.max_stroke};
  std::vector<double> deformations;
  for (double c : c_path) deformations.push_back(-c);
  const std::vector<PathSample> path = drive_single_absorber(law, deformations);
  EXPECT_NEAR(path[1].stroke, 0.01, 1e-12);
  EXPECT_NEAR(-path[1].force, 3000.0, 1e-9 * F_b);
  EXPECT_NEAR(-path[2].force, 3000.0, 1e-9 * F_b);
  EXPECT_FALSE(path[2].bottomed);
  EXPECT_TRUE(path[3].bottomed);
  EXPECT_NEAR(-path[4].force, F_b + law.stiffness * 0.001, 1e-9 * F_b);  // slope k after bottoming
  EXPECT_NEAR(path[5].force, 0.0, 1e-9 * F_b);                          // unloaded at δ = −s_max
  EXPECT_EQ(path[5].stroke, law.max_stroke);
  // Dissipated: ∫F_c ds over [0, s_max] = (1000 + 3000)/2·0.01 + 3000·0.02 = 80 J.
  EXPECT_NEAR(work_done(path), law.crush_force.integral(0.0, law.max_stroke), 1e-9 * 80.0);
  EXPECT_NEAR(law.crush_force.integral(0.0, law.max_stroke), 80.0, 1e-12);
}

// Newton through the bottoming event: an absorber in parallel with an elastic bar, one load step
// from rest to a load that bottoms it. The response is piecewise linear in the axial motion and the
// tangent exact on every piece, so Newton lands on the solution one iteration after its iterate
// enters the final (bottomed) piece: quadratic convergence in its piecewise-linear form. An
// inconsistent tangent (k·h/(k + h) kept after bottoming) would overshoot every iteration by the
// factor (k_bar + k)/(k_bar + k·h/(k + h)) ≈ 25 here and diverge but for the line search.
TEST(AbsorberElement, NewtonConvergesInAFewIterationsThroughBottoming) {
  const double L = 0.4;
  const Material steel = elastic_material(200e9, 0.3, 7850);
  const Section rod = solid_round(0.002);
  const HardeningTube tube{5000.0, 5e5, 5e7, 0.002};
  SeatSpec spec = testing::straight_beam({0, 0, 0}, {L, 0, 0}, 1, rod, steel);
  spec.absorbers.push_back({1, 1, 2, tube.law()});
  spec.supports.push_back({2, {DofCode::Free, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed, DofCode::Fixed}, {}});
  const SeatModel m = build_seat_model(spec);
  const double k_bar = steel.E * rod.area / L;
  ASSERT_LT(k_bar + tube.k * tube.h / (tube.k + tube.h), 0.1 * (k_bar + tube.k));
  // Compression c = 1.5 mm past bottoming: P = k_bar·c + k·(c − s_max).
  const double c = tube.bottoming_compression() + 0.0015;
  const double P = k_bar * c + tube.k * (c - tube.s_max);
  SeatState s = initial_state(m);
  Eigen::VectorXd load = zero_load(m);
  add_nodal_load(m, load, 1, {-P, 0, 0});
  SolveOptions options;
  options.max_bisections = 0;  // one step, no help from load cutting
  const SolveReport report = solve_equilibrium(m, s, 0.0, load, options);
  EXPECT_EQ(report.substeps, 1);
  // After the linear predictor, at most one Newton step per piece the iterate can stand on (elastic,
  // stroking, bottomed), the one from the bottomed piece being exact: ≤ 3. The bar's co-rotational
  // axial force is linear in the chord length, so nothing else needs iterating.
  EXPECT_LE(report.iterations, 3);  // measured: 2
  EXPECT_TRUE(absorber_bottomed(m, s, 0));
  // Exact for the linear bar and law: residual tolerance 1e-8 of P over the bar's stiffness.
  EXPECT_NEAR(-s.node_u_W[1].x(), c, 1e-8 * P / k_bar);
  EXPECT_NEAR(-absorber_force(s, 0), tube.k * (c - tube.s_max), 1e-6 * P);
}

}  // namespace
}  // namespace sim::fe
