#include "sim/multibody/joint_resistance_flexion_torsion.h"

#include <cmath>
#include <stdexcept>

#include "sim/multibody/joint_flexion_torsion.h"
#include "sim/multibody/rotation.h"

namespace sim::mb {

FlexionTorsionResistance::FlexionTorsionResistance(TabulatedDofParams flexion, TabulatedDofParams torsion, double damping,
                                                   double friction)
    : flexion_(flexion), torsion_(torsion), flexion_table_(flexion.loading), torsion_table_(torsion.loading),
      damping_(damping) {
  if (!(damping >= 0.0)) throw std::invalid_argument("FlexionTorsionResistance: damping must be >= 0");
  friction_.limit = friction;
  friction_.validate("FlexionTorsionResistance");
}

namespace {
// ∂γ/∂ω_C for γ = 2 atan2(q_z, q_w) (see the header).
Vec3 torsion_gradient(const Quat& r) {
  const double n = r.w() * r.w() + r.z() * r.z();
  if (!(n > 1e-24)) return Vec3::Zero();  // α = π: torsion undefined
  return Vec3(r.z() * r.x() - r.w() * r.y(), r.w() * r.x() + r.z() * r.y(), n) / n;
}
}  // namespace

FlexionTorsionResistanceState FlexionTorsionResistance::initial_state(const double* q) const {
  const FlexionTorsionAngles a = JointFlexionTorsion{}.angles(q);
  return {flexion_.initial_state(a.flexion), torsion_.initial_state(a.torsion), quat_from(q).normalized()};
}

Vec3 FlexionTorsionResistance::torque_C(const double* q, const double* v, const FlexionTorsionResistanceState& s) const {
  const Quat r = quat_from(q).normalized();
  const FlexionTorsionAngles a = JointFlexionTorsion{}.angles(q);
  const Vec3 w(v[0], v[1], v[2]);
  Vec3 tau = -flexion_.elastic(a.flexion, s.flexion) * (r.conjugate() * a.bending_axis_J);
  tau -= torsion_.elastic(a.torsion, s.torsion) * torsion_gradient(r);
  tau -= damping_ * w;
  if (friction_.limit > 0.0) tau += friction_.torque(deflection_from_anchor(r, s.friction_anchor), w);
  return tau;
}

void FlexionTorsionResistance::commit(const double* q, FlexionTorsionResistanceState& s) const {
  const FlexionTorsionAngles a = JointFlexionTorsion{}.angles(q);
  flexion_.commit(a.flexion, s.flexion);
  torsion_.commit(a.torsion, s.torsion);
  const Quat r = quat_from(q).normalized();
  s.friction_anchor = anchor_keeping(r, friction_.committed_deflection(deflection_from_anchor(r, s.friction_anchor)));
}

double FlexionTorsionResistance::elastic_potential(const double* q) const {
  const FlexionTorsionAngles a = JointFlexionTorsion{}.angles(q);
  return flexion_table_.integral(0.0, a.flexion) + torsion_table_.integral(0.0, a.torsion);
}

}  // namespace sim::mb
