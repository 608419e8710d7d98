// Output points (occupants[i].output_points): a body point's position, velocity and acceleration
// in W and relative to the sled, against the closed-form motion of a free spinning block; the
// filter class a point names, applied after the run and kept on the channel; bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/error.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/io/recording_io.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kSpin = 3.0;  // rad/s about z
const Vector3d kPelvis(0.3, 0.1, 0.5);
const Vector3d kQ(0.1, 0.0, 0.0);  // the point, in the block's frame

// One block with equal principal inertias (so its spin is constant), started at kPelvis with
// the given motion relative to the sled; {points} are its output_points entries.
std::string block_deck(const std::string& gravity, const std::string& motion, const std::string& pulse,
                       const std::string& points, const std::string& channel_interval = "0.0005") {
  return R"(title: output points
units: SI
environment: {gravity: )" + gravity + R"(}
occupants:
  - name: occ
    model:
      name: block
      units: SI
      segments:
        - {name: block, parent: ~, mass: 10, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1],
           ellipsoids: [{name: block, semi_axes: [0.1, 0.1, 0.1]}]}
      accelerometers: [{name: head, segment: block}]
    position: {pelvis: [0.3, 0.1, 0.5], )" + motion + R"(}
    seating: {method: none}
    output_points:
)" + points + R"(
pulse: )" + pulse + R"(
solver: {t_end: 0.05, integrator: rk4, dt: 1e-4}
output: {channel_interval: )" + channel_interval + R"(, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

Vector3d sample(const sim::Recording& r, const std::string& prefix, size_t k) {
  return {channel(r, prefix + ".x").values[k], channel(r, prefix + ".y").values[k], channel(r, prefix + ".z").values[k]};
}

Matrix3d rot_z(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

TEST(OutputPoints, WorldFrameMotionOfASpinningBlockInFreeFlight) {
  const Vector3d v0(1.0, 0.5, 2.0), w(0, 0, kSpin), g(0, 0, -sim::kStandardGravity);
  const sim::Recording r = run_deck_text(
      "points_world", block_deck("1 g", "velocity: [1, 0.5, 2], angular_velocity: [0, 0, 3]", "{}",
                                 "      - {name: tip, segment: block, point: [0.1, 0, 0], frame: world}"));
  ASSERT_EQ(channel(r, "occ.tip.position.x").group, "occ_points");
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double t = r.time[k];
    const Vector3d q_W = rot_z(kSpin * t) * kQ;
    const Vector3d p = kPelvis + v0 * t + 0.5 * g * t * t + q_W;
    const Vector3d v = v0 + g * t + w.cross(q_W);
    const Vector3d a = g + w.cross(w.cross(q_W));
    EXPECT_LT((sample(r, "occ.tip.position", k) - p).norm(), 1e-10) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.velocity", k) - v).norm(), 1e-9) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.accel", k) - a).norm(), 1e-8) << "t = " << t;
  }
}

// A sled moving at 10 m/s and braking at 100 m/s², no gravity: the free block keeps its 10 m/s
// in W, so relative to the sled it moves forward at 100 t and accelerates at +100 m/s².
TEST(OutputPoints, SledFrameMotionUnderABrakingSled) {
  const sim::Recording r = run_deck_text(
      "points_braking", block_deck("0", "angular_velocity: [0, 0, 3]",
                                   "{initial_velocity: [10, 0, 0], acceleration: {x: {x: [0, 1], y: [-100, -100]}}}",
                                   "      - {name: tip, segment: block, point: [0.1, 0, 0]}"));
  const Vector3d w(0, 0, kSpin), a_rel(100.0, 0, 0);
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double t = r.time[k];
    const Vector3d q = rot_z(kSpin * t) * kQ;
    EXPECT_LT((sample(r, "occ.tip.position", k) - (kPelvis + 0.5 * a_rel * t * t + q)).norm(), 1e-10) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.velocity", k) - (a_rel * t + w.cross(q))).norm(), 1e-9) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.accel", k) - (a_rel + w.cross(w.cross(q)))).norm(), 1e-8) << "t = " << t;
  }
}

// A sled pitching at 2 rad/s about its origin, the block held at rest in W (its start velocity
// cancels the sled's ω × r, its spin the sled's ω): relative to the sled the point turns the other
// way, r(t) = Ry(−2t) r0, with ṙ = −ω × r and r̈ = ω × (ω × r) (the centrifugal and Coriolis
// terms of the sled frame cancel to that).
TEST(OutputPoints, SledFrameMotionInAPitchingSled) {
  const Vector3d w(0, 2, 0), r0 = kPelvis + kQ;
  const Vector3d v_rel = -w.cross(kPelvis);
  const std::string motion = "velocity: [" + num(v_rel.x()) + ", " + num(v_rel.y()) + ", " + num(v_rel.z()) +
                             "], angular_velocity: [0, -2, 0]";
  const fs::path deck = write_text(fresh_dir("points_pitching") / "deck.yaml",
                                   block_deck("0", motion, "{attitude_rate: [0, 2, 0]}",
                                              "      - {name: tip, segment: block, point: [0.1, 0, 0]}\n"
                                              "      - {name: tip_w, segment: block, point: [0.1, 0, 0], frame: world}"));
  const sim::solver::Model m = sim::solver::build_model(sim::load_deck(deck));
  ASSERT_LT((m.pulse.at(0.0).w_WS_S - w).norm(), 1e-15) << "the pitch rate is ω about the sled's y";
  const sim::Recording r = sim::solver::simulate(m);
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double t = r.time[k];
    EXPECT_LT((sample(r, "occ.tip_w.position", k) - r0).norm(), 1e-10) << "at rest in W, t = " << t;
    const Vector3d rel = Eigen::AngleAxisd(-2.0 * t, Vector3d::UnitY()).toRotationMatrix() * r0;
    EXPECT_LT((sample(r, "occ.tip.position", k) - rel).norm(), 1e-10) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.velocity", k) + w.cross(rel)).norm(), 1e-9) << "t = " << t;
    EXPECT_LT((sample(r, "occ.tip.accel", k) - w.cross(w.cross(rel))).norm(), 1e-8) << "t = " << t;
  }
}

// A point that names CFC 60 holds exactly the J211 filter of the same point unfiltered, the class
// stays on its channels, and a recording written and read back keeps it.
TEST(OutputPoints, ChannelsOfAPointWithACfcAreFilteredAfterTheRunAndSayWhichClass) {
  const fs::path dir = fresh_dir("points_cfc");
  const sim::Recording r = run_deck(write_text(dir / "deck.yaml",
      block_deck("1 g", "velocity: [1, 0.5, 2], angular_velocity: [0, 0, 30]", "{}",
                 "      - {name: raw, segment: block, point: [0.1, 0, 0], frame: world, quantities: [acceleration]}\n"
                 "      - {name: filtered, segment: block, point: [0.1, 0, 0], frame: world, quantities: [acceleration], cfc: 60}",
                 "0.0001")));
  EXPECT_EQ(r.find("occ.raw.position.x"), nullptr) << "only the quantities asked for";
  const double dt = sim::uniform_sample_interval(r.time);
  for (const char* axis : {"x", "y", "z"}) {
    const sim::Channel& raw = channel(r, std::string("occ.raw.accel.") + axis);
    const sim::Channel& filtered = channel(r, std::string("occ.filtered.accel.") + axis);
    EXPECT_EQ(raw.cfc, 0);
    EXPECT_EQ(filtered.cfc, 60);
    EXPECT_EQ(filtered.values, sim::cfc_filter(raw.values, dt, sim::Cfc::k60)) << axis;
  }
  // The 30 rad/s spin (4.8 Hz) passes CFC 60 almost whole; the filter is not a no-op on it, though.
  EXPECT_NE(channel(r, "occ.filtered.accel.x").values, channel(r, "occ.raw.accel.x").values);
  sim::write_recording(r, dir / "out");
  sim::write_channels_csv(r, dir / "out");
  const sim::Recording back = sim::read_recording(dir / "out");
  EXPECT_EQ(channel(back, "occ.filtered.accel.x").cfc, 60);
  EXPECT_EQ(channel(back, "occ.raw.accel.x").cfc, 0);
}

std::string refusal(const std::string& name, const std::string& points, const std::string& interval = "0.0005") {
  try {
    (void)sim::load_deck(write_text(fresh_dir(name) / "deck.yaml", block_deck("0", "velocity: [0, 0, 0]", "{}", points, interval)));
  } catch (const sim::InputError& e) {
    return e.key_path() + ": " + e.message();
  }
  return "accepted";
}

TEST(OutputPoints, BadPointsAreRefusedNamingTheKey) {
  EXPECT_EQ(refusal("points_clash", "      - {name: head, segment: block}"),
            "occupants[0].output_points[0].name: 'head' already names a channel of occupant 'occ'");
  EXPECT_EQ(refusal("points_twice", "      - {name: a, segment: block}\n      - {name: a, segment: block}"),
            "occupants[0].output_points[1].name: 'a' already names a channel of occupant 'occ'");
  EXPECT_EQ(refusal("points_segment", "      - {name: a, segment: knee}"),
            "occupants[0].output_points[0].segment: occupant model 'block' has no segment 'knee'");
  EXPECT_EQ(refusal("points_quantity", "      - {name: a, segment: block, quantities: [jerk]}"),
            "occupants[0].output_points[0].quantities[0]: expected position, velocity or acceleration, found 'jerk'");
  const std::string rate = refusal("points_rate", "      - {name: a, segment: block, cfc: 1000}", "0.001");
  EXPECT_EQ(rate.rfind("occupants[0].output_points[0].cfc: ", 0), 0u) << rate;
  EXPECT_NE(rate.find("output.channel_interval"), std::string::npos) << rate;
}

}  // namespace
