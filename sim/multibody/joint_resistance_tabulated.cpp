#include "sim/multibody/joint_resistance_tabulated.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sim::mb {

TabulatedDof::TabulatedDof(TabulatedDofParams p) : p_(std::move(p)), friction_(p_.stick_slip()) {
  if (p_.loading.empty()) throw std::invalid_argument("TabulatedDof: loading table is empty");
  if (!(p_.hysteresis_slope >= 0.0) || !std::isfinite(p_.hysteresis_slope))
    throw std::invalid_argument("TabulatedDof: hysteresis_slope must be >= 0");
  if (!(p_.damping >= 0.0)) throw std::invalid_argument("TabulatedDof: damping must be >= 0");
  friction_.validate("TabulatedDof");
  if (p_.unloading && p_.unloading->empty()) throw std::invalid_argument("TabulatedDof: unloading table is empty");
}

TabulatedDofState TabulatedDof::initial_state(double x0) const { return {x0, p_.loading(x0), x0}; }

double TabulatedDof::elastic(double x, const TabulatedDofState& s) const {
  const double f = p_.loading(x);
  if (!hysteretic()) return f;
  const double u = p_.unloading ? (*p_.unloading)(x) : 0.0;
  const double lo = std::min(f, u), hi = std::max(f, u);
  double trial;
  if (p_.hysteresis_slope > 0.0) {
    trial = s.T + p_.hysteresis_slope * (x - s.x);
  } else {  // infinite slope: straight to the band edge in the direction of motion
    const double inf = std::numeric_limits<double>::infinity();
    trial = x > s.x ? inf : (x < s.x ? -inf : s.T);
  }
  return std::clamp(trial, lo, hi);
}

double TabulatedDof::torque(double x, double x_dot, const TabulatedDofState& s) const {
  return -(elastic(x, s) + p_.damping * x_dot) + friction_.torque(x - s.anchor, x_dot);
}

void TabulatedDof::commit(double x, TabulatedDofState& s) const {
  s.T = elastic(x, s);
  s.x = x;
  s.anchor = x - friction_.committed_deflection(x - s.anchor);
}

}  // namespace sim::mb
