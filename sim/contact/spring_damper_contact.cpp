#include "sim/contact/spring_damper_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sim::contact {

SpringDamperContact::SpringDamperContact(double stiffness, double damping, double exponent, double damping_exponent)
    : k_(stiffness), c_(damping), e_(exponent), p_(damping_exponent) {
  const auto need = [](bool ok, const char* name, double v) {
    if (!ok) throw std::invalid_argument(std::string("SpringDamperContact: ") + name + " is out of range: " + std::to_string(v));
  };
  need(std::isfinite(k_) && k_ > 0.0, "stiffness", k_);
  need(std::isfinite(c_) && c_ >= 0.0, "damping", c_);
  need(std::isfinite(e_) && e_ >= 1.0, "exponent", e_);
  need(std::isfinite(p_) && p_ >= 0.0, "damping_exponent", p_);
}

double SpringDamperContact::potential(double delta) const {
  return delta > 0.0 ? k_ * std::pow(delta, e_ + 1.0) / (e_ + 1.0) : 0.0;
}

NormalForce SpringDamperContact::force(const State&, double delta, double delta_rate) const {
  NormalForce f;
  if (delta <= 0.0) return f;
  f.elastic = k_ * std::pow(delta, e_);
  f.damping = c_ * std::pow(delta, p_) * delta_rate;
  f.total = std::max(0.0, f.elastic + f.damping);
  return f;
}

void SpringDamperContact::commit(State& s, double delta, double delta_rate) const { commit_elastic_law(*this, s, delta, delta_rate); }

}  // namespace sim::contact
