// Free fall: an occupant with no contacts, whose joints start at rest at their springs' zero,
// falls as one rigid body: every body accelerates at g, so every accelerometer reads a − g = 0,
// and every point moves as p0 + v0 t + ½ g t².
#include <gtest/gtest.h>

#include "solver_test_util.h"

namespace {

using namespace solver_test;

// Three segments on a ball joint and a hinge, springs and dampers at rest, accelerometers off
// the mass centres (a wrong joint force would show there first), launched with a velocity.
const std::string kFreeFallDeck = R"(title: free fall
units: SI
environment: {gravity: 9.80665}
occupants:
  - name: occ
    model:
      name: falling-three-link
      units: SI
      segments:
)" + std::string(kThreeLinkSegments) + R"(      accelerometers:
        - {name: head, segment: head, point: [0.05, 0.02, 0.1]}
        - {name: chest, segment: torso, point: [0.1, 0, 0.3]}
        - {name: pelvis, segment: pelvis, point: [-0.1, 0.05, -0.05]}
    position: {pelvis: [0.2, 0.1, 3.0], orientation: [10 deg, 20 deg, 5 deg], velocity: [1.5, -0.5, 2.0]}
    seating: {method: none}
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.5, integrator: rk4, dt: 1e-3}
output: {channel_interval: 0.01, print_interval: 0.05, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";

TEST(FreeFall, EveryAccelerometerReadsZeroAndPointsFollowTheParabola) {
  const sim::Recording rec = run_deck_text("free_fall", kFreeFallDeck);
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  ASSERT_GT(rec.time.size(), 10u);
  const double g = 9.80665;
  const Eigen::Vector3d v0(1.5, -0.5, 2.0);
  for (const std::string sensor : {"occ.head", "occ.chest", "occ.pelvis"}) {
    // a − g = 0 exactly in exact arithmetic; 1e-9 m/s² is 1e-10 g, far above the round-off of
    // the ABA (~1e-14 m/s²) and far below any real joint force (a 1 N·m spring torque on these
    // bodies gives > 1e-2 m/s²).
    for (const char* axis : {"x", "y", "z", "res"})
      for (double a : channel(rec, sensor + ".accel." + axis).values) ASSERT_NEAR(a, 0.0, 1e-9) << sensor << "." << axis;
    // RK4 integrates a constant acceleration exactly: the position error is round-off of
    // 50 steps on metres (~1e-14 m); 1e-9 m leaves room and still sees a 1e-7 g error.
    const sim::Channel& x = channel(rec, sensor + ".position.x");
    const sim::Channel& y = channel(rec, sensor + ".position.y");
    const sim::Channel& z = channel(rec, sensor + ".position.z");
    const Eigen::Vector3d p0(x.values[0], y.values[0], z.values[0]);
    for (size_t k = 0; k < rec.time.size(); ++k) {
      const double t = rec.time[k];
      const Eigen::Vector3d expected = p0 + v0 * t + Eigen::Vector3d(0, 0, -0.5 * g * t * t);
      ASSERT_NEAR(x.values[k], expected.x(), 1e-9) << sensor << " t = " << t;
      ASSERT_NEAR(y.values[k], expected.y(), 1e-9) << sensor << " t = " << t;
      ASSERT_NEAR(z.values[k], expected.z(), 1e-9) << sensor << " t = " << t;
    }
  }
  // Every body's mass centre (snapshots), not only the instrumented points; and no rotation.
  const sim::Snapshot& first = rec.snapshots.front();
  ASSERT_GE(rec.snapshots.size(), 5u);
  for (const sim::Snapshot& s : rec.snapshots) {
    const double t = s.time;
    for (size_t b = 0; b < s.bodies.size(); ++b) {
      const Eigen::Vector3d expected = first.bodies[b].p_WBcm + v0 * t + Eigen::Vector3d(0, 0, -0.5 * g * t * t);
      EXPECT_LT((s.bodies[b].p_WBcm - expected).norm(), 1e-9) << s.bodies[b].name << " t = " << t;
      EXPECT_LT((s.bodies[b].R_WB - first.bodies[b].R_WB).norm(), 1e-12) << s.bodies[b].name << " t = " << t;
    }
  }
  // The energy bookkeeping sees a closed system: potential turns into kinetic energy.
  const sim::Channel& err = channel(rec, "energy.balance_error");
  const double scale = max_abs(channel(rec, "energy.kinetic")) + max_abs(channel(rec, "energy.potential"));
  EXPECT_LT(max_abs(err), 1e-10 * scale);  // round-off on ~1e3 J
}

}  // namespace
