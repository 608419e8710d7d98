#pragma once
// Energy bookkeeping of one contact law (or friction element, or belt), kept in its state.
//
//   work       = ∫ F dδ, the work the bodies did on the law (trapezoid rule over accepted steps)
//   stored     = the energy the law would give back if unloaded now (elastic potential)
//   dissipated = work − stored
//
// The solver sums these over all contacts: kinetic + potential + Σ stored + Σ dissipated + ...
// must equal the work of the external loads.
namespace sim::contact {

struct ContactEnergy {
  double work = 0.0;    // J
  double stored = 0.0;  // J
  double dissipated() const { return work - stored; }
  // Adds the trapezoid ½(F0 + F1)(x1 − x0) of one accepted step.
  void add_step(double x0, double f0, double x1, double f1) { work += 0.5 * (f0 + f1) * (x1 - x0); }
};

// History of a normal law with no memory of its own (the exponential cushion, the spring-damper):
// the last accepted deflection and force, for the trapezoidal work account.
struct ElasticLawState {
  double delta_prev = 0.0;  // m, at the last accepted step (clamped at 0)
  double force_prev = 0.0;  // N
  ContactEnergy energy;
};

// Accepts a step of such a law: its force law.force(s, δ, δ̇).total, its stored energy
// law.potential(δ).
template <class Law>
void commit_elastic_law(const Law& law, ElasticLawState& s, double delta, double delta_rate) {
  const double x = delta > 0.0 ? delta : 0.0;
  const double f = law.force(s, delta, delta_rate).total;
  s.energy.add_step(s.delta_prev, s.force_prev, x, f);
  s.energy.stored = law.potential(x);
  s.delta_prev = x;
  s.force_prev = f;
}

}  // namespace sim::contact
