#pragma once
// Coulomb friction of a tightened joint (the SOM-TA dummy's hold torque M_D, SAE J963), as an
// elastic–perfectly-plastic "stick spring" whose anchor slides when the joint slips:
//
//   δ = θ − a                          deflection from the anchor a (a history variable)
//   τ = −clamp(k·δ + c·θ̇, −M_D, M_D)    k = M_D/θ_s, c = k·t_c
//   at an accepted step:  a ← θ − clamp(δ, −θ_s, θ_s)     (slip moves the anchor)
//
// Why not tanh(θ̇/ε)·M_D (the regularised sign): below M_D it does not hold, it creeps at
// θ̇ = ε·artanh(load/M_D); and near θ̇ = 0 it is a damper M_D/ε (3,000 N·m·s/rad on a hip at
// ε = 0.01 rad/s), whose rate M_D/(ε·I) ≈ 40,000 1/s bounded every explicit step of a seated
// three-occupant run at 7·10⁻⁵ s. The stick spring holds any load below M_D exactly (to within θ_s
// of elastic give) and slides at exactly M_D above it. Its frequency is bounded by the geometry of
// the joints it serves: M_D = n·g·m·r for the distal subtree (mass m, mass centre at r, n = 1 or
// 2 g), I ≥ m·r², so k/I ≤ n·g/(θ_s·r): 150 rad/s for a head 5 cm from its pivot at θ_s = 0.5°.
// The spring's damping c = k·t_c takes out the stick oscillation (ζ = ω·t_c/2).
//
// The vector form acts on a rotation vector (a ball joint's bending): clamp on the norm. On an
// orientation q stuck at an anchor orientation, the deflection is log(anchor⁻¹·q) (in q's frame)
// and the committed anchor is q·exp(−kept): the two helpers below.
#include "sim/multibody/rotation.h"
#include "sim/multibody/spatial.h"

namespace sim::mb {

struct StickSlipFriction {
  double limit = 0.0;                  // M_D [N·m] ≥ 0, the sliding torque
  double stick_angle = 8.726646e-3;    // θ_s [rad] > 0: elastic give at which sliding starts (0.5°)
  double stick_time = 2e-3;            // t_c [s] ≥ 0: damping of the stick spring, c = k·t_c
  // Throws std::invalid_argument naming `who` and the bad field.
  void validate(const char* who) const;
  double stiffness() const { return limit / stick_angle; }  // k [N·m/rad]

  // (δ, θ̇) -> τ [N·m] on θ, |τ| ≤ M_D.
  double torque(double deflection, double rate) const;
  // δ -> the deflection kept after an accepted step (|.| ≤ θ_s).
  double committed_deflection(double deflection) const;
  // The same on rotation vectors [rad, rad/s] -> torque vector [N·m], |τ| ≤ M_D.
  Vec3 torque(const Vec3& deflection, const Vec3& rate) const;
  Vec3 committed_deflection(const Vec3& deflection) const;
};

// The rotation vector from the anchor orientation to q, log(anchor⁻¹·q), shortest arc [rad].
inline Vec3 deflection_from_anchor(const Quat& q, const Quat& anchor) { return quat_log(anchor.conjugate() * q); }
// The anchor that leaves q deflected by `kept`: anchor⁻¹·q = exp(kept).
inline Quat anchor_keeping(const Quat& q, const Vec3& kept) { return (q * quat_exp(-kept)).normalized(); }

}  // namespace sim::mb
