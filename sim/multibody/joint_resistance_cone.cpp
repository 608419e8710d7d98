#include "sim/multibody/joint_resistance_cone.h"

#include <cmath>
#include <stdexcept>

#include "sim/multibody/rotation.h"

namespace sim::mb {

namespace {
Mat3 R_W(const TreeData& d, int b) { return b < 0 ? Mat3::Identity() : d.X_WB[b].R(); }
Vec3 w_W(const TreeData& d, int b) { return b < 0 ? Vec3::Zero() : Vec3(d.X_WB[b].R() * d.V_WB[b].ang()); }
}  // namespace

BendingCone bending_cone(const TreeData& d, int parent, int child, const Vec3& k_m_P, const Vec3& k_n_C) {
  BendingCone c;
  c.k_m_W = R_W(d, parent) * k_m_P;
  c.k_n_W = R_W(d, child) * k_n_C;
  c.cross_W = c.k_m_W.cross(c.k_n_W);
  c.angle = std::atan2(c.cross_W.norm(), c.k_m_W.dot(c.k_n_W));
  return c;
}

BallJointResistance::BallJointResistance(const BallJointResistanceParams& p)
    : p_(p), bending_(p.bending), friction_(p.bending.friction()) {
  if (!(p.axis_parent_P.norm() > 1e-12) || !(p.axis_child_C.norm() > 1e-12))
    throw std::invalid_argument("BallJointResistance: segment axes must be nonzero");
  if (!(p.twist_stiffness >= 0.0) || !(p.twist_damping >= 0.0))
    throw std::invalid_argument("BallJointResistance: twist_stiffness and twist_damping must be >= 0");
  if ((p.R_PC_reference * p.R_PC_reference.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-9)
    throw std::invalid_argument("BallJointResistance: R_PC_reference is not a rotation");
  p_.axis_parent_P.normalize();
  p_.axis_child_C.normalize();
}

double BallJointResistance::twist_angle(const Tree& tree, const TreeData& d, int child) const {
  const int parent = tree.body_parent[child];
  const Mat3 R_PC = R_W(d, parent).transpose() * d.X_WB[child].R();
  Quat r(Mat3(p_.R_PC_reference.transpose() * R_PC));
  if (r.w() < 0) r.coeffs() = -r.coeffs();
  return 2.0 * std::atan2(r.vec().dot(p_.axis_child_C), r.w());
}

Quat BallJointResistance::relative_orientation(const Tree& tree, const TreeData& d, int child) const {
  return Quat(Mat3(R_W(d, tree.body_parent[child]).transpose() * d.X_WB[child].R())).normalized();
}

Vec3 BallJointResistance::bending_deflection_C(const Quat& q_PC, const Quat& anchor_PC) const {
  const Vec3 phi = deflection_from_anchor(q_PC, anchor_PC);
  return phi - phi.dot(p_.axis_child_C) * p_.axis_child_C;
}

Vec3 BallJointResistance::torque_on_child_W(const Tree& tree, const TreeData& d, int child, const Quat& anchor_PC) const {
  const int parent = tree.body_parent[child];
  const BendingCone c = bending_cone(d, parent, child, p_.axis_parent_P, p_.axis_child_C);
  const double s = c.cross_W.norm();
  Vec3 tau = Vec3::Zero();
  if (s > 1e-12) tau -= bending_.elastic(c.angle) / s * c.cross_W;  // −E(β) n
  const Vec3 w_rel = w_W(d, child) - w_W(d, parent);
  const double w_twist = w_rel.dot(c.k_n_W);
  const Vec3 w_perp = w_rel - w_twist * c.k_n_W;
  const Mat3& R_WC = d.X_WB[child].R();
  if (friction_.limit > 0.0)
    tau += R_WC * friction_.torque(bending_deflection_C(relative_orientation(tree, d, child), anchor_PC), R_WC.transpose() * w_perp);
  tau -= p_.bending.damping * w_perp;
  if (p_.twist_stiffness > 0.0 || p_.twist_damping > 0.0)
    tau -= (p_.twist_stiffness * twist_angle(tree, d, child) + p_.twist_damping * w_twist) * c.k_n_W;
  return tau;
}

Quat BallJointResistance::committed_anchor(const Tree& tree, const TreeData& d, int child, const Quat& anchor_PC) const {
  const Quat q_PC = relative_orientation(tree, d, child);
  return anchor_keeping(q_PC, friction_.committed_deflection(bending_deflection_C(q_PC, anchor_PC)));
}

void add_joint_torque(const Tree& tree, const TreeData& d, int b, const Vec3& tau_W, VecX& qfrc) {
  const int nv = tree.body_nv[b];
  if (nv == 0) return;
  Vec6 f;
  f << d.X_WB[b].R().transpose() * tau_W, Vec3::Zero();
  qfrc.segment(tree.body_v_adr[b], nv) += d.joint[b].S.transpose() * f;
}

}  // namespace sim::mb
