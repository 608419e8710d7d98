#pragma once
// SOM-TA cushion law (somta.md §3.2, eqs. 40–44): exponential force–deflection with damping
// proportional to the current stiffness (Rayleigh form with the mass term dropped).
//
//   F_e = A (e^{bδ} − 1)                 (40)
//   K   = dF_e/dδ = A b e^{bδ}            (43)
//   C   = α K,  α = C0 / (A b)            (42), (44)  → C(0) = C0
//   F   = max(0, F_e + C δ̇)  for δ > 0, else 0   (never pulls: modern choice)
//
// Stored energy: ∫₀^δ F_e = A (e^{bδ} − 1)/b − A δ.
#include "sim/contact/contact_energy.h"
#include "sim/contact/normal_force.h"

namespace sim::contact {

class ExponentialCushion {
 public:
  using State = ElasticLawState;

  // A (N) > 0, b (1/m) > 0, C0 (N·s/m) ≥ 0. Throws std::invalid_argument naming the parameter.
  ExponentialCushion(double A, double b, double C0);

  // (state, δ, δ̇) → force. Pure.
  NormalForce force(const State& s, double delta, double delta_rate) const;
  // Accepts the step ending at (δ, δ̇): energy and history.
  void commit(State& s, double delta, double delta_rate) const;

  double stiffness(double delta) const;   // K (N/m), eq. 43
  double damping(double delta) const;     // C (N·s/m), eq. 42
  double potential(double delta) const;   // J
  // (F) → δ with F_e(δ) = F: the static deflection under a load F ≥ 0.
  double deflection_at(double force) const;

  double A() const { return A_; }
  double b() const { return b_; }
  double C0() const { return C0_; }

 private:
  double A_, b_, C0_;
};

}  // namespace sim::contact
