// Free flight with no dissipation: an occupant whose ball joint and hinge carry undamped linear
// springs, preloaded by the initial joint angles, with no gravity and no contacts. The bodies
// counter-rotate about the joints (the deck cannot give the root an angular velocity; the spin
// comes from the preloaded ball joint). Energy, linear and angular momentum are conserved.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kBallStiffness = 200.0;   // N·m/rad
constexpr double kHingeStiffness = 50.0;   // N·m/rad

const std::string kDeck = R"(title: free flight
environment: {gravity: 0}
occupants:
  - name: occ
    model:
      name: spinning-three-link
      units: SI
      segments:
        - {name: pelvis, parent: ~, mass: 20, com: [0.01, 0, 0], inertia: [0.2, 0.15, 0.2],
           ellipsoids: [{name: pelvis, semi_axes: [0.12, 0.16, 0.1]}]}
        - name: torso
          parent: pelvis
          mass: 30
          com: [0.02, 0.01, 0.2]
          inertia: [0.8, 0.7, 0.4]
          joint: {name: lumbar, type: ball, in_parent: [0, 0, 0.1], resistance: {model: linear, stiffness: )" +
                          std::to_string(kBallStiffness) + R"(}}
        - name: head
          parent: torso
          mass: 4.5
          com: [0, 0, 0.1]
          inertia: [0.02, 0.025, 0.015]
          joint: {name: neck, type: hinge, axis: [0, 1, 0], in_parent: [0, 0, 0.45], resistance: {model: linear, stiffness: )" +
                          std::to_string(kHingeStiffness) + R"(}}
    position: {pelvis: [0, 0, 1], velocity: [1.0, 0.3, -0.2], joints: {lumbar: [30, 20, 40], neck: 35}}
    seating: {method: none}
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.3, integrator: dopri5, rtol: 1e-10, atol: 1e-12, dt: 1e-5, dt_max: 1e-3}
output: {channel_interval: 2e-4, print_interval: 2e-4, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";

// Rotation vector of R (the log map), for the ball spring's energy ½ k |φ|².
Vector3d rotation_vector(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Spring energy from the snapshot alone: relative rotations of the segment frames (the inline
// segments have no joint frames, so the joint frames are the segment axes).
double spring_energy(const sim::Snapshot& s) {
  const Matrix3d R_PT = body(s, "pelvis").R_WB.transpose() * body(s, "torso").R_WB;
  const Matrix3d R_TH = body(s, "torso").R_WB.transpose() * body(s, "head").R_WB;
  const Vector3d phi = rotation_vector(R_PT);
  const double theta = std::atan2(R_TH(0, 2), R_TH(0, 0));  // a rotation about y
  return 0.5 * kBallStiffness * phi.squaredNorm() + 0.5 * kHingeStiffness * theta * theta;
}

struct Segment {
  std::string name;
  double mass;
  Matrix3d I_G;  // about the mass centre, segment axes
};

TEST(FreeFlight, EnergyAndMomentaAreConserved) {
  const fs::path deck = write_text(fresh_dir("free_flight") / "free_flight.yaml", kDeck);
  const sim::DeckSpec spec = sim::load_deck(deck);
  const sim::Recording rec = sim::solver::simulate(sim::solver::build_model(spec));
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  ASSERT_EQ(rec.snapshots.size(), rec.time.size());  // one snapshot per sample

  // Energy from the recording: kinetic from its channel, the springs' from the snapshots.
  const sim::Channel& kinetic = channel(rec, "energy.kinetic");
  const double E0 = kinetic.values[0] + spring_energy(rec.snapshots[0]);
  ASSERT_GT(spring_energy(rec.snapshots[0]), 10.0);  // the preload is there
  double worst = 0.0, swing = 0.0;
  for (size_t k = 0; k < rec.time.size(); ++k) {
    const double E = kinetic.values[k] + spring_energy(rec.snapshots[k]);
    worst = std::max(worst, std::abs(E - E0));
    swing = std::max(swing, std::abs(kinetic.values[k] - kinetic.values[0]));
  }
  ASSERT_GT(swing, 0.1 * E0);  // energy really moves between springs and bodies
  // dopri5 at rtol 1e-10 over ~0.3 s of ~3 Hz oscillation: the global error is of order 1e-9
  // relative; the issue asks for a drift below 1e-6.
  EXPECT_LT(worst / std::abs(E0), 1e-6);
  for (double p : channel(rec, "energy.potential").values) ASSERT_EQ(p, 0.0);  // no gravity

  // Momenta from the snapshots: velocities by central differences of positions and rotations.
  std::vector<Segment> segs;
  for (const sim::SegmentSpec& s : spec.occupants[0].model.segments) segs.push_back({s.name, s.mass, s.inertia_B()});
  double M = 0.0;
  for (const Segment& s : segs) M += s.mass;
  const auto centre = [&](const sim::Snapshot& s) {
    Vector3d c = Vector3d::Zero();
    for (const Segment& g : segs) c += g.mass * body(s, g.name).p_WBcm;
    return Vector3d(c / M);
  };
  const Vector3d v0(1.0, 0.3, -0.2);  // all bodies start with it: P = M v0, L about the centre = 0
  const Vector3d c0 = centre(rec.snapshots[0]);
  double worst_c = 0.0, worst_L = 0.0, L_scale = 0.0, worst_T = 0.0;
  for (size_t k = 1; k + 1 < rec.snapshots.size(); ++k) {
    const sim::Snapshot &a = rec.snapshots[k - 1], &s = rec.snapshots[k], &b = rec.snapshots[k + 1];
    const double h = b.time - s.time;
    // Linear momentum: the mass centre moves on a straight line at v0.
    worst_c = std::max(worst_c, (centre(s) - c0 - v0 * s.time).norm());
    const Vector3d c = centre(s), vc = (centre(b) - centre(a)) / (2 * h);
    Vector3d L = Vector3d::Zero();
    double T = 0.0, scale = 0.0;
    for (const Segment& g : segs) {
      const sim::SnapBody &ba = body(a, g.name), &bs = body(s, g.name), &bb = body(b, g.name);
      const Vector3d v = (bb.p_WBcm - ba.p_WBcm) / (2 * h);
      const Matrix3d W = (bb.R_WB - ba.R_WB) / (2 * h) * bs.R_WB.transpose();  // ω× in W
      const Vector3d w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
      const Matrix3d I_W = bs.R_WB * g.I_G * bs.R_WB.transpose();
      const Vector3d Lg = I_W * w + g.mass * (bs.p_WBcm - c).cross(v - vc);
      L += Lg;
      scale += (I_W * w).norm() + g.mass * ((bs.p_WBcm - c).cross(v - vc)).norm();
      T += 0.5 * g.mass * v.squaredNorm() + 0.5 * w.dot(I_W * w);
    }
    worst_L = std::max(worst_L, L.norm());
    L_scale = std::max(L_scale, scale);
    worst_T = std::max(worst_T, std::abs(T - kinetic.values[k]) / std::abs(E0));
  }
  // The integrator's error on positions of ~1 m at rtol 1e-10: 1e-8 m leaves a margin of 100.
  EXPECT_LT(worst_c, 1e-8) << "the mass centre leaves its straight line";
  // Central differences at h = 0.2 ms of motions up to ~30 rad/s: error ~ (hω)²/6 ≈ 6e-6
  // relative; a torque acting on one side of a joint only would give L of order the scale.
  ASSERT_GT(L_scale, 1.0);
  EXPECT_LT(worst_L / L_scale, 1e-4) << "angular momentum about the mass centre";
  // The kinetic channel agrees with the kinetic energy from the differenced motion.
  EXPECT_LT(worst_T, 1e-4) << "energy.kinetic against the snapshots";
}

// The solver's own balance channel (kinetic + potential − E0 − ∫ joint power dt) must say the
// same as the independent energy above.
TEST(FreeFlight, BalanceErrorChannelShowsTheConservation) {
  const sim::Recording rec = run_deck_text("free_flight_balance", kDeck);
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const double E0 = channel(rec, "energy.kinetic").values[0] - channel(rec, "energy.external_work").values[0];
  double scale = std::abs(E0);
  for (double w : channel(rec, "energy.external_work").values) scale = std::max(scale, std::abs(w));
  // The same 1e-6 of the energy scale (the largest spring work) as the independent check.
  EXPECT_LT(max_abs(channel(rec, "energy.balance_error")) / scale, 1e-6);
}

}  // namespace
