// Tests sim/solver/belt_position.cpp on the helicopter sample's Part 572 in its four-point
// harness: where the belts lie when fitted, and that a body moved under them takes them off
// their zones (14 CFR 27.562(c)(3), (c)(4)).
#include "sim/solver/belt_position.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/core/units.h"
#include "sim/deck/load_deck.h"
#include "sim/multibody/rotation.h"
#include "sim/solver/build_model.h"
#include "sim/solver/dynamics.h"

namespace sim::solver {
namespace {

const Model& harness_model() {
  static const Model m = build_model(load_deck(std::string(SEATSIM_SOURCE_DIR) + "/samples/helicopter-troop-seat/deck.yaml"));
  return m;
}

// The state with the occupant's root moved by `shift_W` and turned by `pitch` about W's y, the
// belts re-solved over it from where they lay (each belt's side held in W, as after a step).
State moved(double pitch, const Eigen::Vector3d& shift_W) {
  const Model& m = harness_model();
  State s = initial_state(m);
  for (auto& b : s.belt) {
    b.lap.path.side_W = b.lap.path.side_found_W;
    for (auto& sh : b.shoulders) sh.path.side_W = sh.path.side_found_W;
  }
  mb::VecX q = s.mb.q;
  for (int i = 0; i < 3; ++i) q[i] += shift_W[i];
  const mb::Quat turned = mb::Quat(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())) * mb::quat_from(q.data() + 3);
  mb::quat_to(turned.normalized(), q.data() + 3);
  s.mb.q = q;
  evaluate(m, s, 0.0, s.mb.q, s.mb.v);
  return s;
}

TEST(BeltPosition, FittedBeltsLieMidwayOnTheirZones) {
  const Model& m = harness_model();
  const State s = initial_state(m);
  // Part 572 zones (data/occupants/somta-part572-50th-3d.yaml): pelvis 2.83 in from the hip-joint
  // axis to the iliac crests, shoulder 2.0 in to 7.4 in from the midline.
  EXPECT_NEAR(lap_pelvis_margin(m, s, 0), 0.5 * 2.83 * kInch, 1e-12);
  EXPECT_NEAR(strap_shoulder_margin(m, s, 0, 0), 0.5 * 5.4 * kInch, 1e-12);
  EXPECT_NEAR(strap_shoulder_margin(m, s, 0, 1), 0.5 * 5.4 * kInch, 1e-12);
  // The harness pulls the pelvis back and down (the lap anchors behind and below the hips).
  const double angle = lap_pelvis_angle(m, s, 0);
  EXPECT_GT(angle, 0.0);
  EXPECT_LT(angle, std::numbers::pi / 2);
}

TEST(BeltPosition, APelvisTurnedUnderTheLapBeltTakesItOffThePelvis) {
  const Model& m = harness_model();
  const double on = lap_pelvis_margin(m, moved(0.0, Eigen::Vector3d::Zero()), 0);
  for (double deg : {-3.0, 3.0}) {  // a few degrees slide the belt a few mm: still on
    const double margin = lap_pelvis_margin(m, moved(deg * std::numbers::pi / 180, Eigen::Vector3d::Zero()), 0);
    EXPECT_GT(margin, 0.0) << deg;
    EXPECT_LT(margin, on) << deg;
  }
  for (double deg : {-35.0, 35.0}) {  // over the crests one way, onto the thighs the other
    const double margin = lap_pelvis_margin(m, moved(deg * std::numbers::pi / 180, Eigen::Vector3d::Zero()), 0);
    EXPECT_LT(margin, 0.0) << deg;
  }
}

TEST(BeltPosition, ATorsoMovedOutFromUnderTheStrapsTakesThemOffTheShoulders) {
  const Model& m = harness_model();
  // The occupant moved to its right under the harness: the left strap slides out toward the
  // shoulder tip, the right one in toward the neck, each about 0.37 mm per mm of the move; at
  // 0.2 m both have left their zones (midway, 68.6 mm from either edge, when fitted).
  const State off = moved(0.0, Eigen::Vector3d(0.0, -0.2, 0.0));
  EXPECT_LT(strap_shoulder_margin(m, off, 0, 0), 0.0);
  EXPECT_LT(strap_shoulder_margin(m, off, 0, 1), 0.0);
  const State near = moved(0.0, Eigen::Vector3d(0.0, -0.1, 0.0));
  EXPECT_GT(strap_shoulder_margin(m, near, 0, 0), 0.0);
  EXPECT_LT(strap_shoulder_margin(m, near, 0, 0), 0.5 * 5.4 * kInch - 0.03);
  // The occupant and the harness are symmetric: the left strap of a move to the right is the
  // right strap of the same move to the left (to the wrap path's tolerance).
  const State mirror = moved(0.0, Eigen::Vector3d(0.0, 0.1, 0.0));
  EXPECT_NEAR(strap_shoulder_margin(m, near, 0, 0), strap_shoulder_margin(m, mirror, 0, 1), 1e-6);
  EXPECT_NEAR(strap_shoulder_margin(m, near, 0, 1), strap_shoulder_margin(m, mirror, 0, 0), 1e-6);
}

}  // namespace
}  // namespace sim::solver
