#include "sim/solver/discrete_spring.h"

#include "sim/multibody/point_kinematics.h"
#include "sim/solver/state.h"

namespace sim::solver {
namespace {

using Eigen::Vector3d;

struct EndMotion {
  Vector3d p_W, v_W;
};

EndMotion end_motion(const State& s, int body, const Vector3d& p) {
  if (body >= 0) return {mb::point_position_W(s.data, body, p), mb::point_velocity_W(s.data, body, p)};
  const Vector3d r_W = s.sled.R_WS * p;
  return {s.sled.p_WSo_W + r_W, s.sled.v_WSo_W + (s.sled.R_WS * s.sled.w_WS_S).cross(r_W)};
}

}  // namespace

double spring_length(const Model& m, const State& s, size_t i) {
  const SpringModel& k = m.springs[i];
  return (end_motion(s, k.body[1], k.p[1]).p_W - end_motion(s, k.body[0], k.p[0]).p_W).norm();
}

SpringResult evaluate_spring(const Model& m, const State& s, size_t i) {
  const SpringModel& k = m.springs[i];
  const EndMotion e0 = end_motion(s, k.body[0], k.p[0]), e1 = end_motion(s, k.body[1], k.p[1]);
  SpringResult r;
  r.p_W[0] = e0.p_W;
  r.p_W[1] = e1.p_W;
  const Vector3d d = e1.p_W - e0.p_W;
  r.length = d.norm();
  // Coincident ends have no line to act along; a spring that passes through zero length is slack
  // there for an instant (the force is continuous only if the law is 0 at that deformation).
  if (r.length < 1e-12) return r;
  const Vector3d u = d / r.length;
  const double sign = k.compression ? -1.0 : 1.0;
  r.deformation = sign * (r.length - s.spring_free_length[i]);
  r.rate = sign * u.dot(e1.v_W - e0.v_W);
  r.force = k.law.force(s.spring[i], r.deformation, r.rate).total;
  r.f0_W = sign * r.force * u;
  return r;
}

}  // namespace sim::solver
