#pragma once
// Planar (3-DOF) joint, for the root of a 2-D occupant (SOM-TA 2.2: "restricted to motion in the
// X–Z plane"): translation in the joint frame's x–z plane and rotation about its y axis.
// q = (x [m], z [m], θ [rad]): p_JC = (x, 0, z), R_JC = R_y(θ) (SOM-TA eq. 3, θ about +Y).
// v = (ω_y [rad/s], u_x, u_z [m/s]): the body's angular velocity about y and the velocity of its
// origin in the child frame C, like JointFree's body coordinates. S is constant, cJ = 0.
// Chart (R² × SO(2), centred at q):
//   q ⊕ Δ = (p + R_y(θ)(Δ_x, 0, Δ_z), θ + Δ_θ),  Δ = (Δ_θ, Δ_x, Δ_z) ordered like v
//   Δ̇ = (ω_y, R_y(Δ_θ)(u_x, 0, u_z)), since ṗ = R_y(θ + Δ_θ) u.
#include "sim/multibody/joint_kinematics.h"

namespace sim::mb {

struct JointPlanar {
  int nq() const { return 3; }
  int nv() const { return 3; }
  const char* type_name() const { return "planar"; }
  void calc(const double* q, const double* v, JointKinematics& k) const;
  void neutral(double* q) const { q[0] = q[1] = q[2] = 0.0; }
  void integrate(const double* q, const double* dq, double* q_out) const;
  void difference(const double* q0, const double* q1, double* dq) const;
  void chart_rate(const double* dq, const double* v, double* dq_dot) const;
};

// Setting a planar joint's state from quantities in the parent frame J (the plane's frame):
//   q (3) <- pose X_JC = (R_JC, p_JC)
//   v (3) <- angular velocity w_JC_J [rad/s] and velocity of C's origin v_JCo_J [m/s], in J
// Both throw std::invalid_argument when the pose or velocity leaves the plane: R_JC not a
// rotation about y, p_JC.y ≠ 0, w_JC_J not along y or v_JCo_J.y ≠ 0 (beyond 1e-9 relative).
void planar_joint_set_pose(double* q, const Mat3& R_JC, const Vec3& p_JC);
void planar_joint_set_velocity(double* v, const Mat3& R_JC, const Vec3& w_JC_J, const Vec3& v_JCo_J);

}  // namespace sim::mb
