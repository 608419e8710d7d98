#include "sim/multibody/joint_planar.h"

#include <cmath>
#include <stdexcept>

#include "sim/multibody/rotation.h"

namespace sim::mb {
namespace {

// (x, z) of R_y(θ)·(u_x, 0, u_z).
Eigen::Vector2d turn(double theta, double ux, double uz) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * ux + s * uz, -s * ux + c * uz};
}

constexpr double kPlaneTolerance = 1e-9;

}  // namespace

// (q, v) -> X_J = (R_y(θ), (x, 0, z)), S = [(ŷ, 0), (0, x̂), (0, ẑ)], vJ = S v, cJ = 0.
void JointPlanar::calc(const double* q, const double* v, JointKinematics& k) const {
  k.X_J = Transform(rot_y(q[2]), Vec3(q[0], 0.0, q[1]));
  k.S.setZero(6, 3);
  k.S(1, 0) = 1.0;
  k.S(3, 1) = 1.0;
  k.S(5, 2) = 1.0;
  k.vJ = Motion(Vec3(0.0, v[0], 0.0), Vec3(v[1], 0.0, v[2]));
  k.cJ = Motion::Zero();
}

void JointPlanar::integrate(const double* q, const double* dq, double* q_out) const {
  const Eigen::Vector2d d = turn(q[2], dq[1], dq[2]);
  q_out[0] = q[0] + d.x();
  q_out[1] = q[1] + d.y();
  q_out[2] = q[2] + dq[0];
}

void JointPlanar::difference(const double* q0, const double* q1, double* dq) const {
  const Eigen::Vector2d d = turn(-q0[2], q1[0] - q0[0], q1[1] - q0[1]);
  dq[0] = q1[2] - q0[2];
  dq[1] = d.x();
  dq[2] = d.y();
}

void JointPlanar::chart_rate(const double* dq, const double* v, double* dq_dot) const {
  const Eigen::Vector2d r = turn(dq[0], v[1], v[2]);
  dq_dot[0] = v[0];
  dq_dot[1] = r.x();
  dq_dot[2] = r.y();
}

void planar_joint_set_pose(double* q, const Mat3& R_JC, const Vec3& p_JC) {
  if ((R_JC.col(1) - Vec3::UnitY()).norm() > kPlaneTolerance)
    throw std::invalid_argument("planar joint: the rotation is not about the plane's normal y");
  if (std::abs(p_JC.y()) > kPlaneTolerance * std::max(1.0, p_JC.norm()))
    throw std::invalid_argument("planar joint: the position is off the x-z plane (y = " + std::to_string(p_JC.y()) + " m)");
  q[0] = p_JC.x();
  q[1] = p_JC.z();
  q[2] = std::atan2(R_JC(0, 2), R_JC(0, 0));  // R_y(θ): R(0, 2) = sin θ, R(0, 0) = cos θ
}

void planar_joint_set_velocity(double* v, const Mat3& R_JC, const Vec3& w_JC_J, const Vec3& v_JCo_J) {
  const double scale = std::max(1.0, w_JC_J.norm() + v_JCo_J.norm());
  if (std::hypot(w_JC_J.x(), w_JC_J.z()) > kPlaneTolerance * scale || std::abs(v_JCo_J.y()) > kPlaneTolerance * scale)
    throw std::invalid_argument("planar joint: the velocity leaves the x-z plane");
  const Vec3 u = R_JC.transpose() * v_JCo_J;
  v[0] = w_JC_J.y();
  v[1] = u.x();
  v[2] = u.z();
}

}  // namespace sim::mb
