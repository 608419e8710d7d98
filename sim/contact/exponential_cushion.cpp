#include "sim/contact/exponential_cushion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sim::contact {

ExponentialCushion::ExponentialCushion(double A, double b, double C0) : A_(A), b_(b), C0_(C0) {
  if (!std::isfinite(A) || !(A > 0.0))
    throw std::invalid_argument("ExponentialCushion: A must be finite and > 0 N, got " + std::to_string(A));
  if (!std::isfinite(b) || !(b > 0.0))
    throw std::invalid_argument("ExponentialCushion: b must be finite and > 0 1/m, got " + std::to_string(b));
  if (!std::isfinite(C0) || C0 < 0.0)
    throw std::invalid_argument("ExponentialCushion: C0 must be finite and >= 0 N*s/m, got " + std::to_string(C0));
}

double ExponentialCushion::stiffness(double delta) const { return A_ * b_ * std::exp(b_ * std::max(delta, 0.0)); }

double ExponentialCushion::damping(double delta) const {
  const double alpha = C0_ / (A_ * b_);  // eq. 44
  return alpha * stiffness(delta);       // eq. 42
}

double ExponentialCushion::potential(double delta) const {
  if (delta <= 0.0) return 0.0;
  return A_ * std::expm1(b_ * delta) / b_ - A_ * delta;
}

double ExponentialCushion::deflection_at(double force) const { return std::log1p(std::max(force, 0.0) / A_) / b_; }

NormalForce ExponentialCushion::force(const State&, double delta, double delta_rate) const {
  NormalForce f;
  if (delta <= 0.0) return f;
  f.elastic = A_ * std::expm1(b_ * delta);  // eq. 40
  f.damping = damping(delta) * delta_rate;
  f.total = std::max(0.0, f.elastic + f.damping);
  return f;
}

void ExponentialCushion::commit(State& s, double delta, double delta_rate) const { commit_elastic_law(*this, s, delta, delta_rate); }

}  // namespace sim::contact
