#pragma once
// Linear and nonlinear (power-law, Hunt–Crossley) spring-damper contact:
//
//   F = max(0, k δ^e + c δ^p δ̇)   for δ > 0, else 0
//
// e = 1, p = 0: the linear spring-damper (Kelvin–Voigt). e = 3/2, p = 3/2: Hunt–Crossley for
// Hertzian contact (no force jump at touch-down). Stored energy k δ^{e+1}/(e+1).
#include "sim/contact/contact_energy.h"
#include "sim/contact/normal_force.h"

namespace sim::contact {

class SpringDamperContact {
 public:
  using State = ElasticLawState;
  // k (N/m^e) > 0, e ≥ 1, c (N·s/m^{p+1}) ≥ 0, p ≥ 0. Throws std::invalid_argument naming the parameter.
  SpringDamperContact(double stiffness, double damping, double exponent = 1.0, double damping_exponent = 0.0);

  NormalForce force(const State& s, double delta, double delta_rate) const;
  void commit(State& s, double delta, double delta_rate) const;
  double potential(double delta) const;

 private:
  double k_, c_, e_, p_;
};

}  // namespace sim::contact
