// Tests sim/multibody/integrator.cpp (Rk4Integrator) with aba.cpp against MuJoCo 2.2.2's RK4
// (tests/multibody/mujoco_trajectory.h): 0.3 s trajectories of both sample trees from a random
// state, in free flight and under a 16 g pulse on the root. Skipped when MuJoCo is not installed.
//
// Why they differ, and by how much. Both are the classical RK4 tableau on the same ODE (same
// tree, same forces: the pulse is held over each step in both). seatsim writes every stage in the
// chart centred at the step's start, with the chart rate Δ̇ = J_r⁻¹(Δ)·ω for rotations, so it keeps
// 4th order on SO(3). MuJoCo's mj_RungeKutta sums the stages' joint velocities as if they were
// chart rates (Δ̇ = ω, then mj_integratePos), dropping ½·Δ×ω. Within a step Δ ≈ ω t + ½ ω̇ t², so
// Δ×ω ≈ ½ t² ω×ω̇ and the dropped increment is ∫₀ʰ ¼ t² |ω×ω̇| dt = h³ |ω×ω̇| / 12 a step: over T
// the rotations drift apart by about
//     B = h²/12 · T · max |ω×ω̇|          (second order in h)
// while seatsim's own RK4 error (∝ h⁴) is round-off at h = 1e-4 s. Measured (h = 1e-4 s): free
// flight 1.7e-9 rad (12 segments), 3.2e-9 (15 segments), 0.7 and 0.6 of B; under the pulse 1.4e-6
// and 5.8e-6 rad, 0.23 and 1.4 of B (the error propagates through the dynamics of the whipping
// limbs), velocities 2.4e-9 / 4.7e-9 and 1.9e-5 / 4.7e-4 rad/s. The tests require the difference
// below 4 B (the margin for that propagation), and that it falls 4× when h halves (3.5 to 4.5,
// measured 4.00): a modelling difference (a wrong inertia, force, frame) would not vanish with h.
#include <gtest/gtest.h>

#include "sim/multibody/sample_trees.h"

#if __has_include(<mujoco/mujoco.h>)
#include "tests/multibody/mujoco_trajectory.h"

namespace sim::mb {
namespace {

constexpr double kT = 0.3;  // s, a crash's duration

struct Case {
  const char* name;
  Tree tree;
  bool pulse;
};

std::vector<Case> cases() {
  return {{"12-segment, free flight", sample_somta_tree(), false}, {"12-segment, 16 g pulse", sample_somta_tree(), true},
          {"15-segment, free flight", sample_hybrid3_tree(), false}, {"15-segment, 16 g pulse", sample_hybrid3_tree(), true}};
}

class MuJoCoTrajectory : public testing::Test {
 protected:
  void SetUp() override {
    if (!mj_.ok()) GTEST_SKIP() << "libmujoco.so.2.2.2 not installed";
  }
  // 0.3 s at step h from the bench's random state (seed 1).
  oracle::TrajectoryComparison compare(const Case& c, double h) {
    std::string err;
    mjModel* m = oracle::load_model(mj_, c.tree, "trajectory_test" + std::to_string(c.tree.nbody), err);
    EXPECT_NE(m, nullptr) << err;
    if (!m) return {};
    mjData* d = mj_.makeData(m);
    VecX q0, v0;
    oracle::random_state(c.tree, 1, q0, v0);
    const int n = static_cast<int>(std::lround(kT / h));
    const oracle::TrajectoryComparison r = oracle::compare_trajectories(mj_, m, d, c.tree, q0, v0, h, n, c.pulse ? &pulse_ : nullptr);
    mj_.deleteData(d);
    mj_.deleteModel(m);
    return r;
  }
  oracle::MuJoCo mj_;
  oracle::RootPulse pulse_;
};

TEST_F(MuJoCoTrajectory, AgreeToTheSecondOrderTermMuJoCoDropsInRotations) {
  for (const Case& c : cases()) {
    const double h = 1e-4;
    const oracle::TrajectoryComparison r = compare(c, h), r2 = compare(c, 2 * h);
    const double B = h * h / 12 * kT * r.max_curvature;
    ASSERT_GT(B, 0.0) << c.name;
    EXPECT_LT(r.worst.q, 4 * B) << c.name;
    // A rotation error δθ of a frame turning at |ω| moves velocities by ~|ω| δθ (measured 0.07 to
    // 0.85 of |v|max·B).
    EXPECT_LT(r.worst.v, 4 * B * r.max_abs_v) << c.name;
    const double order = r2.final_state.q / r.final_state.q;
    EXPECT_GT(order, 3.5) << c.name;
    EXPECT_LT(order, 4.5) << c.name;
  }
}

// The difference is MuJoCo's, not seatsim's: in free flight seatsim's RK4 at h and at h/2 agree
// to round-off (measured ≤ 5e-14 over 3,000 steps; RK4's own error there is ~(|ω| h)⁴ ≈ 1e-16).
// Under the held pulse, halving h changes the held force, so only free flight is a clean test.
TEST_F(MuJoCoTrajectory, SeatsimRk4IsConvergedAtTheBenchStep) {
  for (const Case& c : cases()) {
    if (c.pulse) continue;
    VecX q0, v0;
    oracle::random_state(c.tree, 1, q0, v0);
    oracle::SeatsimRk4 a(c.tree, q0, v0), b(c.tree, q0, v0);
    for (int k = 0; k < 3000; ++k) a.step(1e-4);
    for (int k = 0; k < 6000; ++k) b.step(5e-5);
    const oracle::StateDifference e = oracle::state_difference(c.tree, a.state().q, a.state().v, b.state().q, b.state().v);
    EXPECT_LT(e.q, 1e-12) << c.name;
    EXPECT_LT(e.v, 1e-12) << c.name;
  }
}

}  // namespace
}  // namespace sim::mb
#endif
