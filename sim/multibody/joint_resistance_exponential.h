#pragma once
// SOM-TA's exponential element law (SOM-TA 2.5.6: "the lumbar spine and neck of the
// two-dimensional model possess exponential stiffness characteristics, in the form of equation
// (40), for both axial and rotational deformation"), for one coordinate x (the arc beam's
// extension δ [m] or bending φ [rad]):
//
//   F(x) = A (e^{b|x|} − 1) sign(x)                         eq. 40, F = A(e^{bδ} − 1)
//   C(x) = α K(x),  K = A b e^{b|x|},  α = C0 / (A b)        eqs. 42-44: C(0) = C0
//   τ = −F(x) − C(x) ẋ                                        generalized force on x
//   V(x) = (A/b)(e^{b|x|} − 1) − A|x|                         stored energy, V′ = F
//
// Eq. 40 is SOM-TA's cushion law, compression only. SOM-TA gives no sign rule for a beam, which
// deforms both ways; seatsim makes the law odd (the same stiffening in tension and compression,
// flexion and extension; assumed, docs/multibody.md). The coefficients are not in the OCR.
namespace sim::mb {

struct ExponentialSpringDamper {
  double A = 0.0;   // [N or N·m] > 0
  double b = 0.0;   // [1/m or 1/rad] > 0
  double C0 = 0.0;  // damping at x = 0 [N·s/m or N·m·s/rad] ≥ 0

  ExponentialSpringDamper() = default;
  // Throws std::invalid_argument naming the bad coefficient.
  ExponentialSpringDamper(double A_, double b_, double C0_);
  double elastic(double x) const;                  // F(x)
  double damping(double x) const;                  // C(x)
  double stiffness(double x) const;                // K(x) = dF/dx
  double torque(double x, double x_dot) const { return -elastic(x) - damping(x) * x_dot; }
  double potential(double x) const;                // V(x)
};

}  // namespace sim::mb
