#pragma once
// Closed forms (oracles for tests/samples/static_collapse_test.cpp and the seat-only checks of
// docs/validation.md, tools/validation) of a cantilever of length L (m) bent by a pure end moment
// into a circular arc, with a solid rectangular section b × d (m, d in the plane of bending) of an
// elastic–perfectly plastic material (E, σy in Pa).
//   tip deflection at curvature κ (1/m): δ(κ) = (1 − cos κL)/κ
//   first yield: κ_y = 2σy/(E·d), M_y = σy·b·d²/6 = EI·κ_y
//   past it: M(κ) = M_y·(3/2 − ½·(κ_y/κ)²)
// Unloaded from κ_max (elastically, while the moment stays above the reverse yield −(2 − M_max/M_y)·M_y),
// the beam keeps the curvature κ_p = κ_max − M_max/EI at zero moment: the permanent set δ(κ_p).
#include <cmath>

namespace oracles {

struct BentCantilever {
  double E, yield, b, d, L;

  double EI() const { return E * b * d * d * d / 12.0; }
  double first_yield_curvature() const { return 2.0 * yield / (E * d); }
  double moment(double kappa) const {
    const double ky = first_yield_curvature(), My = EI() * ky;
    return kappa <= ky ? EI() * kappa : My * (1.5 - 0.5 * (ky / kappa) * (ky / kappa));
  }
  double tip_deflection(double kappa) const { return (1.0 - std::cos(kappa * L)) / kappa; }
  // The permanent set after bending to κ_max and unloading to zero moment against a moment
  // `at_max` reached there (the closed form's moment(κ_max), or a model's own).
  double permanent_set(double kappa_max, double at_max) const { return tip_deflection(kappa_max - at_max / EI()); }
};

}  // namespace oracles
