#include "sim/restraint/belt_zone.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace sim::restraint {
namespace {

using Eigen::Vector3d;

// The left shoulder of a torso: neck side at y = 0.05, tip at y = 0.19, on the line z = 0.15;
// crossing plane x = 0 (coronal), the crossing over the top counts.
BeltZone left_shoulder() {
  BeltZone z;
  z.p_low = {0.0, 0.05, 0.15};
  z.p_high = {0.0, 0.19, 0.15};
  z.n = Vector3d::UnitX();
  z.prefer = Vector3d::UnitZ();
  return z;
}

// A straight strap from a point behind the shoulder to one in front: it crosses x = 0 at the
// fraction 0.3/(0.3 + 0.1) = 0.75 of the way.
std::vector<Vector3d> strap(double y_back, double y_front, int nodes) {
  const Vector3d a(-0.3, y_back, 0.4), b(0.1, y_front, 0.0);
  std::vector<Vector3d> out;
  for (int i = 0; i < nodes; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / (nodes - 1)));
  return out;
}

TEST(BeltZone, StrapCrossingIsInterpolatedBetweenNodes) {
  for (int nodes : {2, 7, 24}) {  // the crossing does not depend on where the nodes are
    const ZoneCrossing c = zone_crossing(strap(0.16, 0.0, nodes), left_shoulder());
    const double y = 0.16 + 0.75 * (0.0 - 0.16);  // 0.04
    EXPECT_NEAR(c.p.x(), 0.0, 1e-15);
    EXPECT_NEAR(c.p.y(), y, 1e-15) << nodes;
    EXPECT_NEAR(c.p.z(), 0.4 - 0.75 * 0.4, 1e-15);
    EXPECT_NEAR(c.along, y - 0.05, 1e-15);
    EXPECT_NEAR(c.margin, y - 0.05, 1e-15);  // -10 mm: on the neck
  }
}

TEST(BeltZone, MarginIsTheDistanceToTheNearerEdge) {
  const BeltZone z = left_shoulder();
  // Crossings at y = 0.06 (10 mm from the neck), 0.12 (the middle: 70 mm), 0.20 (10 mm past the tip).
  const double ys[] = {0.06, 0.12, 0.20}, margins[] = {0.01, 0.07, -0.01};
  for (int k = 0; k < 3; ++k) {
    const std::vector<Vector3d> path = strap(ys[k], ys[k], 5);  // along x at constant y
    EXPECT_NEAR(zone_crossing(path, z).margin, margins[k], 1e-15) << ys[k];
  }
}

TEST(BeltZone, OfSeveralCrossingsThePreferredSideCounts) {
  // A path that passes the plane twice, low at the front and high over the top: the high one.
  const std::vector<Vector3d> path{{-0.1, 0.10, 0.30}, {0.1, 0.10, 0.30}, {0.1, 0.15, -0.20}, {-0.1, 0.15, -0.20}};
  const ZoneCrossing c = zone_crossing(path, left_shoulder());
  EXPECT_NEAR(c.p.z(), 0.30, 1e-15);
  EXPECT_NEAR(c.p.y(), 0.10, 1e-15);
}

TEST(BeltZone, APathInTheSectionPlaneUsesItsFurthestNode) {
  // A 2-D occupant's lap belt lies in the mid-sagittal plane: its front-most node is the crossing.
  BeltZone pelvis;
  pelvis.p_low = {0.10, 0.0, 0.0};
  pelvis.p_high = {0.10, 0.0, 0.08};
  pelvis.n = Vector3d::UnitY();
  pelvis.prefer = Vector3d::UnitX();
  const std::vector<Vector3d> path{{-0.1, 0.0, -0.2}, {0.12, 0.0, 0.03}, {0.11, 0.0, 0.05}, {-0.1, 0.0, -0.2}};
  const ZoneCrossing c = zone_crossing(path, pelvis);
  EXPECT_NEAR(c.p.z(), 0.03, 1e-15);
  EXPECT_NEAR(c.margin, 0.03, 1e-15);
}

TEST(BeltZone, MirroredZoneJudgesTheRightStrapAsTheLeft) {
  std::vector<Vector3d> right = strap(0.16, 0.0, 9);
  for (Vector3d& p : right) p.y() = -p.y();
  const ZoneCrossing l = zone_crossing(strap(0.16, 0.0, 9), left_shoulder());
  const ZoneCrossing r = zone_crossing(right, mirrored_in_y(left_shoulder()));
  EXPECT_NEAR(l.margin, r.margin, 1e-15);
  EXPECT_NEAR(l.p.y(), -r.p.y(), 1e-15);
}

TEST(BeltZone, PelvisAngleOfASymmetricLapBelt) {
  // Anchors 0.2 m behind and 0.2 m below the front of the pelvis, on both sides: the belt pulls
  // back and down at 45°; anchors level with it: 0°; above it: negative (up the abdomen).
  for (double drop : {0.2, 0.0, -0.1}) {
    const std::vector<Vector3d> path{{-0.1, 0.2, -drop}, {0.1, 0.15, 0.0}, {0.12, 0.0, 0.0},
                                     {0.1, -0.15, 0.0}, {-0.1, -0.2, -drop}};
    const double expected = std::atan2(drop, 0.2);
    EXPECT_NEAR(lap_belt_pelvis_angle(path), expected, 1e-12) << drop;
  }
  EXPECT_NEAR(std::atan2(0.2, 0.2), std::numbers::pi / 4, 1e-15);
}

}  // namespace
}  // namespace sim::restraint
