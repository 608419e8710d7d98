#pragma once
// Ball-joint resistance on the bending-cone angle (SOM-TA eqs. 23-24), with optional twist.
//
//   k_m = R_WP k_m_P (parent segment axis), k_n = R_WC k_n_C (child segment axis)
//   β = atan2(|k_m × k_n|, k_m·k_n)               SOM-TA eq. 23 (β = cos⁻¹ k_m·k_n), robust
//   n = k_m × k_n / |k_m × k_n|                  axis of bending
//   ω_rel = ω_C − ω_P,  ω⊥ = ω_rel − (ω_rel·k_n) k_n   bending part of the relative rate
//
// torque on the child (the parent gets the opposite), in W:
//   τ = −E(β)·n + R_WC·F(φ⊥, ω⊥_C) − J·ω⊥ − (k_t γ + c_t γ̇)·k_n
// E, M_D and J come from a SomtaDummyJoint (its upper side only: β ≥ 0). SOM-TA's J·β̇ along n is
// replaced by J·ω⊥, which equals it for bending in a fixed plane and stays smooth at β = 0 where n
// is undefined. F is the hold torque as a stick spring (stick_slip_friction.h) on the bending part
// φ⊥ of the rotation vector φ of q_anchor⁻¹·q_PC (in C; q_anchor the relative orientation the
// joint is stuck at, a history variable), |F| ≤ M_D; the anchor's twist is reset at every commit,
// so that φ stays small and its bending part is the bending deflection. E·n is computed as E(β)/sin β·(k_m × k_n) and is
// set to 0 when |k_m × k_n| < 1e-12 (E is flat there: the cubic starts with zero slope). The axis
// is also undefined at β = π; keep limit angles below π (a 180° shoulder limit is never active).
// Twist γ: swing-twist angle about k_n_C of R_ref⁻¹·R_PC, R_ref the relative orientation at which
// the twist is zero; γ̇ = ω_rel·k_n.
#include "sim/multibody/configuration.h"
#include "sim/multibody/rotation.h"
#include "sim/multibody/joint_resistance_somta_dummy.h"
#include "sim/multibody/tree_data.h"

namespace sim::mb {

struct BendingCone {
  double angle;  // β [rad] ∈ [0, π]
  Vec3 k_m_W;    // parent axis, unit
  Vec3 k_n_W;    // child axis, unit
  Vec3 cross_W;  // k_m × k_n (|.| = sin β)
};

// parent = −1 is the world (k_m_P then in W).
BendingCone bending_cone(const TreeData& d, int parent, int child, const Vec3& k_m_P, const Vec3& k_n_C);

struct BallJointResistanceParams {
  Vec3 axis_parent_P = Vec3::UnitZ();  // k_m, segment axis in the parent frame (normalised)
  Vec3 axis_child_C = Vec3::UnitZ();   // k_n, segment axis in the child frame (normalised)
  SomtaDummyJointParams bending;       // upper side = the cone limit (Table 6 β)
  double twist_stiffness = 0.0;        // k_t [N·m/rad] ≥ 0
  double twist_damping = 0.0;          // c_t [N·m·s/rad] ≥ 0
  Mat3 R_PC_reference = Mat3::Identity();  // zero-twist relative orientation
};

class BallJointResistance {
 public:
  explicit BallJointResistance(const BallJointResistanceParams& p);  // throws std::invalid_argument
  // Torque on body `child` from its parent, in W [N·m], with the friction stuck at anchor_PC.
  // Needs forward_kinematics.
  Vec3 torque_on_child_W(const Tree& tree, const TreeData& d, int child, const Quat& anchor_PC) const;
  // The child's orientation relative to its parent, R_PC, as a quaternion (the initial anchor).
  Quat relative_orientation(const Tree& tree, const TreeData& d, int child) const;
  // The anchor after an accepted step: moved where the bending slipped, its twist reset.
  Quat committed_anchor(const Tree& tree, const TreeData& d, int child, const Quat& anchor_PC) const;
  double twist_angle(const Tree& tree, const TreeData& d, int child) const;

 private:
  Vec3 bending_deflection_C(const Quat& q_PC, const Quat& anchor_PC) const;
  BallJointResistanceParams p_;
  SomtaDummyJoint bending_;
  StickSlipFriction friction_;
};

// Generalized forces of an internal torque pair across body b's joint: τ on b and −τ on its
// parent, τ_W in W [N·m]. Only b's joint DOFs receive it: qfrc_b += Sᵀ (R_WBᵀ τ_W, 0).
void add_joint_torque(const Tree& tree, const TreeData& d, int b, const Vec3& tau_W, VecX& qfrc);

}  // namespace sim::mb
