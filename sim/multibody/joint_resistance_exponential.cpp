#include "sim/multibody/joint_resistance_exponential.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sim::mb {

ExponentialSpringDamper::ExponentialSpringDamper(double A_, double b_, double C0_) : A(A_), b(b_), C0(C0_) {
  if (!(A > 0.0) || !std::isfinite(A)) throw std::invalid_argument("exponential law: A must be > 0, got " + std::to_string(A));
  if (!(b > 0.0) || !std::isfinite(b)) throw std::invalid_argument("exponential law: b must be > 0, got " + std::to_string(b));
  if (!(C0 >= 0.0) || !std::isfinite(C0)) throw std::invalid_argument("exponential law: C0 must be >= 0, got " + std::to_string(C0));
}

double ExponentialSpringDamper::elastic(double x) const { return std::copysign(A * std::expm1(b * std::abs(x)), x); }

double ExponentialSpringDamper::damping(double x) const { return C0 * std::exp(b * std::abs(x)); }

double ExponentialSpringDamper::stiffness(double x) const { return A * b * std::exp(b * std::abs(x)); }

double ExponentialSpringDamper::potential(double x) const {
  const double u = b * std::abs(x);
  return (A / b) * (std::expm1(u) - u);
}

}  // namespace sim::mb
