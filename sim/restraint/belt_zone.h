#pragma once
// Where a belt lies on the body: the checks of 14 CFR 25.562(c)(3) (the upper torso strap stays
// on the shoulder) and (c)(4) (the lap belt stays on the pelvis), and the belt-to-pelvis angle.
//
// A zone is a stretch of the body between two landmarks of one segment, low → high, and a
// section plane through their midpoint (normal n):
//
//   shoulder   neck side → shoulder tip, plane: the coronal plane (n = the segment's x);
//              the strap must cross the shoulder line between the neck and the acromion
//   pelvis     top of the thighs → iliac crest, plane: the mid-sagittal plane (n = y); the
//              lap belt must cross the body's midline above the thighs and below the crests
//
// The belt's crossing point P is where its polyline passes the section plane (interpolated
// between nodes; of several crossings the one furthest along `prefer`, the side of the body the
// belt should be on: up for a strap over the shoulder, forward for a lap belt). A path that does
// not pass the plane (a 2-D occupant's belt lies in it) gives its node furthest along `prefer`.
// With d = (high − low)/|high − low| and s = (P − low)·d,
//
//   margin = min(s, |high − low| − s)     (m; < 0: off the zone, at the end it left by)
//
// so the margin is the distance to the nearer edge along the landmark line.
#include <span>
#include <vector>

#include <Eigen/Core>

namespace sim::restraint {

struct BeltZone {
  Eigen::Vector3d p_low = Eigen::Vector3d::Zero();   // landmark at the lower edge (neck side, thigh top)
  Eigen::Vector3d p_high = Eigen::Vector3d::Zero();  // landmark at the upper edge (shoulder tip, iliac crest)
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();      // section-plane normal (unit)
  Eigen::Vector3d prefer = Eigen::Vector3d::UnitZ(); // which crossing counts (unit)
};

struct ZoneCrossing {
  double margin = 0.0;                              // m, see above
  double along = 0.0;                               // s, m from the low landmark
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // the crossing, in the zone's frame
};

// The zone and the belt polyline in one frame (the segment's, or both in W).
ZoneCrossing zone_crossing(std::span<const Eigen::Vector3d> nodes, const BeltZone& zone);

// The zone seen in the other half of a body symmetric about its x–z plane (the right shoulder
// from the left one's landmarks).
BeltZone mirrored_in_y(BeltZone zone);

// Belt-to-pelvis angle (rad): the direction in which the lap belt pulls the pelvis (the sum of
// the unit directions from the belt's first and last free spans toward its anchors), in the
// pelvis frame's x–z plane, measured from rearward (−x) toward down (−z):
//
//   u = û_start + û_end,  angle = atan2(−u_z, −u_x)
//
// so a belt pulling back and down at 45° gives +45°, one that pulls up along the abdomen (a
// submarining belt) a negative angle. `nodes` in the pelvis frame, anchors first and last.
double lap_belt_pelvis_angle(std::span<const Eigen::Vector3d> nodes_P);

}  // namespace sim::restraint
