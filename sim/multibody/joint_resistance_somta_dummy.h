#pragma once
// SOM-TA dummy joint (somta digest §2, eqs. 25-30, fig. 9, Table 6), for one scalar joint
// coordinate θ (a hinge angle, a cardan angle, or the bending-cone angle of a ball joint):
//
//   τ = −[ F(θ − a, θ̇) + E(θ) + J·θ̇ ]                  generalized torque on θ [N·m]
//
//   F    the hold torque M_D, constant over the normal range (SAE J963 joint tightening). SOM-TA
//        calls it a moment; a constant restoring moment would push the limb back to the reference,
//        which a tightened friction joint does not do, so seatsim applies it as Coulomb friction
//        that opposes motion: a stick spring on the deflection from an anchor a that slides when
//        the joint slips (stick_slip_friction.h). A load below M_D is held (within θ_s of elastic
//        give); above it the joint slides at M_D.
//   E    the limit moment (joint_resistance_limit.h): a cubic from the start angle to M_L − M_D at
//        β, so that a joint moving into its limit resists with M_D + E = M_L at β, then stiff linear.
//   J    small viscous damping [N·m·s/rad].
// History: the anchor a, one double per coordinate, advanced by committed_anchor at each accepted
// step.
#include "sim/multibody/joint_resistance_limit.h"
#include "sim/multibody/stick_slip_friction.h"
#include "sim/multibody/tree_data.h"

namespace sim::mb {

struct SomtaDummyJointParams {
  double hold_torque = 0.0;               // M_D [N·m] ≥ 0 (see somta_hold_torque)
  double stick_angle = 8.726646e-3;       // θ_s [rad] > 0: elastic give before slipping (0.5°)
  double stick_time = 2e-3;               // t_c [s] ≥ 0: damping of the stick spring
  double damping = 0.0;                   // J [N·m·s/rad] ≥ 0
  LimitSide upper;                        // limit for θ > 0 (limit_angle = 0: none)
  LimitSide lower;                        // limit for θ < 0, as magnitudes (limit_angle = 0: none)
  StickSlipFriction friction() const { return {hold_torque, stick_angle, stick_time}; }
};

class SomtaDummyJoint {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  explicit SomtaDummyJoint(const SomtaDummyJointParams& p);
  // (θ [rad], θ̇ [rad/s], anchor a [rad]) -> τ [N·m] on θ.
  double torque(double theta, double theta_dot, double anchor) const;
  double elastic(double theta) const { return limit_moment(p_.upper, p_.lower, theta); }
  // The friction part of −τ: F(θ − a, θ̇), |F| ≤ M_D.
  double friction(double theta, double theta_dot, double anchor) const;
  // (θ, a) -> the anchor after an accepted step (moved when the joint slipped).
  double committed_anchor(double theta, double anchor) const;
  const SomtaDummyJointParams& params() const { return p_; }

 private:
  SomtaDummyJointParams p_;
  StickSlipFriction friction_;
};

// SOM-TA / SAE J963 sizing of M_D: load_factor × |moment of the weight of the subtree distal to
// `body`'s joint about the joint centre (the origin of body)|, evaluated at the configuration in d
// (forward_kinematics done). The rule is 1 g for the limb joints and 2 g for the torso joints
// (somta digest §2); MADYMO's Hybrid III used limbs horizontal (madymo digest §4). [N·m]
inline constexpr double kSomtaLimbLoadFactor = 1.0;
inline constexpr double kSomtaTorsoLoadFactor = 2.0;
double somta_hold_torque(const Tree& tree, const TreeData& d, int body, double load_factor);

}  // namespace sim::mb
