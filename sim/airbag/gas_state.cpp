#include "sim/airbag/gas_state.h"

#include <cmath>
#include <stdexcept>

namespace sim::airbag {

void GasProperties::validate() const {
  if (!(std::isfinite(k) && k > 1.0)) throw std::invalid_argument("k: the ratio of specific heats must be > 1");
  if (!(std::isfinite(R) && R > 0.0)) throw std::invalid_argument("gas_constant: must be > 0");
  if (!(std::isfinite(p_ambient) && p_ambient > 0.0)) throw std::invalid_argument("ambient_pressure: must be > 0");
  if (!(std::isfinite(T_ambient) && T_ambient > 0.0)) throw std::invalid_argument("ambient_temperature: must be > 0");
}

double pressure(const GasProperties& gas, const GasState& s) {
  return s.volume > 0.0 ? (gas.k - 1.0) * s.energy / s.volume : gas.p_ambient;
}

double temperature(const GasProperties& gas, const GasState& s) {
  return s.mass > 0.0 ? s.energy / (s.mass * gas.cv()) : gas.T_ambient;
}

double density(const GasState& s) { return s.volume > 0.0 ? s.mass / s.volume : 0.0; }

}  // namespace sim::airbag
