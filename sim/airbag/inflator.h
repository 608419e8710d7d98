#pragma once
// The inflator: mass flow and gas temperature against time since deployment (tables from a tank
// test, as MADYMO and LS-DYNA take them). The gas enters with its specific enthalpy c_p·T_in.
#include "sim/core/table.h"

namespace sim::airbag {

struct Inflator {
  Table1D mass_flow;    // kg/s against s since deployment; 0 after its last point
  Table1D temperature;  // K against s since deployment; empty: the ambient temperature
  // Throws std::invalid_argument naming the field: an empty or negative mass flow, a mass flow
  // that is zero throughout, a temperature not > 0.
  void validate() const;
  double mass_flow_at(double t_since_deploy) const;                 // kg/s, 0 before deployment
  double temperature_at(double t_since_deploy, double T_ambient) const;  // K
};

}  // namespace sim::airbag
