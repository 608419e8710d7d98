#include "sim/airbag/inflator.h"

#include <algorithm>
#include <stdexcept>

namespace sim::airbag {

void Inflator::validate() const {
  if (mass_flow.empty()) throw std::invalid_argument("mass_flow: an inflator needs a mass-flow table");
  const std::vector<double>& m = mass_flow.y();
  if (std::any_of(m.begin(), m.end(), [](double v) { return v < 0.0; }))
    throw std::invalid_argument("mass_flow: must not be negative");
  if (std::none_of(m.begin(), m.end(), [](double v) { return v > 0.0; }))
    throw std::invalid_argument("mass_flow: is zero throughout, the bag would never fill");
  const std::vector<double>& T = temperature.y();
  if (std::any_of(T.begin(), T.end(), [](double v) { return !(v > 0.0); }))
    throw std::invalid_argument("temperature: must be > 0 K");
}

double Inflator::mass_flow_at(double t) const { return t < 0.0 ? 0.0 : std::max(0.0, mass_flow(t)); }

double Inflator::temperature_at(double t, double T_ambient) const {
  return temperature.empty() || t < 0.0 ? T_ambient : temperature(t);
}

}  // namespace sim::airbag
