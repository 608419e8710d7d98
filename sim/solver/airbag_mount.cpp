#include "sim/solver/airbag_mount.h"

#include <Eigen/Geometry>

#include "sim/restraint/somta_restraint.h"

namespace sim::solver {

namespace {

// The point half the polyline's length along it.
Eigen::Vector3d middle_of(const std::vector<Eigen::Vector3d>& line) {
  double length = 0.0;
  for (size_t k = 0; k + 1 < line.size(); ++k) length += (line[k + 1] - line[k]).norm();
  double left = 0.5 * length;
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const double piece = (line[k + 1] - line[k]).norm();
    if (left <= piece && piece > 0.0) return line[k] + (left / piece) * (line[k + 1] - line[k]);
    left -= piece;
  }
  return line.back();
}

}  // namespace

FramePose belt_line_frame(const std::vector<Eigen::Vector3d>& line_W, const Eigen::Matrix3d& R_WS) {
  Eigen::Vector3d y = line_W.back() - line_W.front();
  if (y.dot(R_WS.col(1)) < 0.0) y = -y;  // to the occupant's left, whichever end the path starts at
  y.normalize();
  const Eigen::Vector3d x = y.cross(R_WS.col(2)).normalized();
  FramePose X;
  X.R_WF.col(0) = x;
  X.R_WF.col(1) = y;
  X.R_WF.col(2) = x.cross(y);
  X.p_WF = middle_of(line_W);
  return X;
}

FramePose airbag_frame(const State& s, const AirbagModel& a) {
  // The state's belts are sized after its first placement: no belt yet, no lap line.
  if (a.belt < 0 || a.belt >= static_cast<int>(s.belt.size())) return attachment_pose(s, a.attached);
  const std::vector<Eigen::Vector3d> lap = restraint::SomtaRestraint::polylines(s.belt[a.belt]).front();
  // Before the belt is first fitted its path is empty; the bag is not deployed then.
  if (lap.size() < 2) return attachment_pose(s, a.attached);
  return belt_line_frame(lap, s.sled.R_WS);
}

}  // namespace sim::solver
