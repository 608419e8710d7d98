// The MADYMO multi-segment belt in the solver (restraint::SegmentBelt, `type: multi`): a 10 kg
// ball dropped from rest onto a two-segment V belt between fixed anchors 1 m apart, the webbing
// linear (F = k·ε, k = 1e5 N) and elastic, no slip friction. Closed form (energy): the ball
// falls until m·g·z = k·L·ε(z)², ε(z) = √(1 + (z/L)²) − 1, L = 0.5 m, with both segments at the
// same tension k·ε. Checks the body point, the force on the body, the energy account and slip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver_test_util.h"

namespace solver_test {
namespace {

const char* kDeck = R"(title: ball on a V belt
occupants:
  - name: occ
    model:
      name: ball
      units: SI
      segments:
        - {name: pelvis, parent: ~, mass: 10, com: [0, 0, 0], inertia: [0.04, 0.04, 0.04],
           ellipsoids: [{name: ball, semi_axes: [0.1, 0.1, 0.1], region: pelvis}]}
    position: {pelvis: [0, 0, -0.1]}
    seating: {method: none}
belts:
  - name: v
    occupant: occ
    type: multi
    anchors:
      left: {position: [-0.5, 0, 0], attached_to: ground}
      right: {position: [0.5, 0, 0], attached_to: ground}
    path: [left, occ.ball, right]
    webbing:
      loading: [[0, 0], [1, 100000]]
      unloading_slope: 100000
    slip_friction: 0
pulse: {initial_velocity: [0, 0, 0]}
environment: {gravity: 9.80665}
solver: {t_end: 0.2, integrator: rk4, dt: 1.0e-5}
output: {channel_interval: 1.0e-4, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";

TEST(MultiBelt, BallOnAVBeltFallsToTheEnergyClosedForm) {
  const sim::Recording rec = run_deck_text("multi_belt_v", kDeck);
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const double m = 10.0, g = 9.80665, L = 0.5, k = 1e5;
  auto strain = [&](double z) { return std::sqrt(1.0 + (z / L) * (z / L)) - 1.0; };
  double lo = 1e-4, hi = 0.5;  // m·g·z − k·L·ε(z)² changes sign once on (0, 0.5)
  for (int i = 0; i < 200; ++i) {
    const double z = 0.5 * (lo + hi);
    (m * g * z > k * L * strain(z) * strain(z) ? lo : hi) = z;
  }
  const double z_max = 0.5 * (lo + hi);
  // The drop from the potential energy channel; the peak belt force.
  const sim::Channel& pe = channel(rec, "energy.potential");
  const double drop = (pe.values.front() - *std::min_element(pe.values.begin(), pe.values.end())) / (m * g);
  const sim::Channel& f1 = channel(rec, "belt.v.segment1.force");
  const sim::Channel& f2 = channel(rec, "belt.v.segment2.force");
  // RK4 at 10 µs with 0.1 ms samples: the sampled extremes lie within (v·Δt_sample)² of the true
  // ones, ≈1e-7 m here; 1e-5 relative leaves a margin and fails for any wrong force or point.
  EXPECT_NEAR(drop, z_max, 1e-5 * z_max);
  EXPECT_NEAR(max_abs(f1), k * strain(z_max), 1e-5 * k * strain(z_max));
  for (size_t i = 0; i < f1.values.size(); ++i) ASSERT_NEAR(f1.values[i], f2.values[i], 1e-9 * k) << i;  // no friction: one tension
  // Elastic webbing: the belt's work comes back; the balance error stays at integration round-off.
  EXPECT_LT(max_abs(channel(rec, "energy.balance_error")), 1e-6 * m * g * z_max);
}

}  // namespace
}  // namespace solver_test
