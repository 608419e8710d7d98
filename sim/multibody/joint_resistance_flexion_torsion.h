#pragma once
// MADYMO flexion-torsion joint characteristic (madymo-hybrid3 digest §4.3) on a
// JointFlexionTorsion (or JointBall) with q = quaternion of R_JC, v = ω_JC_C:
//
//   τ_C = −T_f(α)·∂α/∂ω − T_t(γ)·∂γ/∂ω − c·ω + F(φ, ω)                torque on the child, in C
//
//   α flexion angle, T_f its TabulatedDof elastic torque (defined for α ≥ 0, NFAC = 0: the same in
//     every bending direction); α̇ = b·ω_J, so ∂α/∂ω = R_JCᵀ b (b the bending axis in J)
//   γ torsion (swing-twist about z_C, γ = 2 atan2(q_z, q_w)), T_t its elastic torque;
//     γ̇ = gᵀω with g = (q_z q_x − q_w q_y, q_w q_x + q_z q_y, q_w² + q_z²)/(q_w² + q_z²), the exact
//     rate, so the elastic torques are the gradient of a potential (energy-consistent; using ω·z_C
//     instead would not be)
//   c damping on the relative angular velocity, F Coulomb friction (one value each, as MADYMO): a
//     stick spring on φ, the rotation vector of q_anchor⁻¹·q (q_anchor the relative orientation the
//     joint is stuck at, committed history), |F| ≤ F_max (stick_slip_friction.h)
// τ_C is also the generalized force on the joint's three velocity coordinates (S = [1; 0]).
// The damping and friction fields of the two TabulatedDofParams are not used.
#include "sim/multibody/joint_resistance_tabulated.h"
#include "sim/multibody/rotation.h"
#include "sim/multibody/spatial.h"
#include "sim/multibody/stick_slip_friction.h"

namespace sim::mb {

struct FlexionTorsionResistanceState {
  TabulatedDofState flexion;
  TabulatedDofState torsion;
  Quat friction_anchor = Quat::Identity();  // R_JC where the friction is stuck
};

class FlexionTorsionResistance {
 public:
  // damping c [N·m·s/rad] ≥ 0, friction F [N·m] ≥ 0 (stick angle and time as StickSlipFriction's
  // defaults); throws std::invalid_argument naming the parameter.
  FlexionTorsionResistance(TabulatedDofParams flexion, TabulatedDofParams torsion, double damping, double friction);
  FlexionTorsionResistanceState initial_state(const double* q) const;
  Vec3 torque_C(const double* q, const double* v, const FlexionTorsionResistanceState& s) const;
  void commit(const double* q, FlexionTorsionResistanceState& s) const;
  // Elastic potential for the elastic (non-hysteretic) case [J]: ∫₀^α T_f + ∫₀^γ T_t.
  double elastic_potential(const double* q) const;

 private:
  TabulatedDof flexion_, torsion_;
  Table1D flexion_table_, torsion_table_;
  double damping_;
  StickSlipFriction friction_;
};

}  // namespace sim::mb
