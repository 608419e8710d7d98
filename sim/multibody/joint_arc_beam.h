#pragma once
// Arc-beam joint: SOM-TA's 2-D deformable spine and neck element (SOM-TA 2.2, eq. 22, fig. 7),
// a massless circular arc of variable length between two segments, bending in the joint's x–z
// plane about y. q = (φ [rad], δ [m]) with φ = θ2 − θ1 the relative rotation of the end tangents
// (flexion positive: the child's z tilts toward +x) and δ = s − s₀ the axial extension of the arc
// length s from its unloaded length s₀. v = q̇. Shear is neglected, as in SOM-TA ("the deformed
// beam elements take the shape of circular arc segments").
//
// The joint frame J sits at the arc's start, tangent z; the child frame C at its end, turned by φ:
//   X_J = (R_y(φ), p),  p = s·(f(φ), 0, g(φ)),  f = (1 − cos φ)/φ,  g = sin φ/φ     (SOM-TA eq. 22
//   with θ1 = 0, θ2 = φ: x2 − x1 = S(cos θ1 − cos θ2)/(θ2 − θ1), z2 − z1 = S(sin θ2 − sin θ1)/(θ2 − θ1))
// In C, with h1 = (1 − cos φ)/φ², h2 = (φ − sin φ)/φ² (series below |φ| = 0.05):
//   S = [ (ŷ, s·(h1, 0, h2)),  (0, (−φ h1, 0, 1 − φ h2)) ]     (columns for φ̇, δ̇)
//   cJ = (0, φ̇ (s φ̇ − φ δ̇)·(h1′, 0, h2′))                     (Ṡ v, components in C)
// The second column is the unit tangent at the arc's midpoint scaled by chord/s, so the generalized
// force on δ is the element's axial force and that on φ its bending moment (SOM-TA 4.4.2.3).
#include "sim/multibody/joint_kinematics.h"

namespace sim::mb {

struct JointArcBeam {
  double rest_length = 1.0;  // s₀ [m] > 0; throws std::invalid_argument otherwise

  JointArcBeam() = default;
  explicit JointArcBeam(double unloaded_length);
  int nq() const { return 2; }
  int nv() const { return 2; }
  const char* type_name() const { return "arc_beam"; }
  void calc(const double* q, const double* v, JointKinematics& k) const;
  void neutral(double* q) const { q[0] = q[1] = 0.0; }
  void integrate(const double* q, const double* dq, double* q_out) const { q_out[0] = q[0] + dq[0], q_out[1] = q[1] + dq[1]; }
  void difference(const double* q0, const double* q1, double* dq) const { dq[0] = q1[0] - q0[0], dq[1] = q1[1] - q0[1]; }
  void chart_rate(const double*, const double* v, double* dq_dot) const { dq_dot[0] = v[0], dq_dot[1] = v[1]; }
};

// End of an arc of length s whose tangent turns by φ, from its start, in the start's tangent frame
// (x, z of eq. 22) [m].
Vec3 arc_end_offset(double phi, double s);

}  // namespace sim::mb
