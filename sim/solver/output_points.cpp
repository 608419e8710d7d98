#include "sim/solver/output_points.h"

#include "sim/criteria/cfc_filter.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/solver/state.h"

namespace sim::solver {

using Eigen::Vector3d;

PointMotion point_motion(const State& s, const OutputPointModel& point) {
  const Vector3d p_WQ = mb::point_position_W(s.data, point.body, point.p_BQ);
  const Vector3d v_WQ = mb::point_velocity_W(s.data, point.body, point.p_BQ);
  const Vector3d a_WQ = mb::point_acceleration_W(s.data, point.body, point.p_BQ);
  if (!point.relative_to_sled) return {p_WQ, v_WQ, a_WQ};
  const pulse::SledKinematics& sled = s.sled;
  const Eigen::Matrix3d R_SW = sled.R_WS.transpose();
  const Vector3d& w = sled.w_WS_S;
  const Vector3d r = R_SW * (p_WQ - sled.p_WSo_W);
  const Vector3d r_dot = R_SW * (v_WQ - sled.v_WSo_W) - w.cross(r);
  const Vector3d r_ddot = R_SW * (a_WQ - sled.a_WSo_W) - sled.alpha_WS_S.cross(r) - w.cross(w.cross(r)) - 2.0 * w.cross(r_dot);
  return {r, r_dot, r_ddot};
}

void filter_output_points(const Model& m, Recording& rec) {
  if (rec.time.size() < 3) return;
  for (const OccupantModel& occ : m.occupants)
    for (const OutputPointModel& point : occ.output_points) {
      if (point.cfc == 0) continue;
      const double dt = uniform_sample_interval(rec.time);
      const std::string prefix = point.channel + ".";
      for (Channel& c : rec.channels)
        if (c.name.starts_with(prefix) && c.group == occ.name + "_points") {
          c.values = cfc_filter(c.values, dt, cfc_from_class(point.cfc));
          c.cfc = point.cfc;
        }
    }
}

}  // namespace sim::solver
