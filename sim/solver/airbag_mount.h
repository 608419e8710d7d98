#pragma once
// Where a gas bag rides: the frame F its centre and axes are given in (docs/airbag.md, "Mounts").
//
// On the sled or the ground: S or W. On a lap belt (the aircraft inflatable lap belt): F rides the
// belt's lap line — its origin at the line's middle (half its length along the polyline), y along
// the line from end to end turned to the sled's left (+y of S), x = y × z_S normalised (forward, in
// the plane normal to the belt), z = x × y (up, as near the sled's as the belt's direction allows).
// The belt's state is the committed one (the lap line moves at the accepted steps, as the belt's
// history does).
#include <vector>

#include <Eigen/Core>

#include "sim/solver/dynamics.h"

namespace sim::solver {

// F on the polyline `line_W` (two or more points) with the sled's axes R_WS.
FramePose belt_line_frame(const std::vector<Eigen::Vector3d>& line_W, const Eigen::Matrix3d& R_WS);

// F of bag `a` at state s.
FramePose airbag_frame(const State& s, const AirbagModel& a);

}  // namespace sim::solver
