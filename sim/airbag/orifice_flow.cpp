#include "sim/airbag/orifice_flow.h"

#include <algorithm>
#include <cmath>

namespace sim::airbag {

double critical_pressure_ratio(double k) { return std::pow(2.0 / (k + 1.0), k / (k - 1.0)); }

double orifice_mass_flow(double discharge, double area, double k, double p_u, double rho_u, double p_d) {
  const double dp = p_u - p_d;
  if (!(dp > 0.0) || !(rho_u > 0.0) || !(area > 0.0)) return 0.0;
  // log r from Δp directly: near r = 1 the ratio itself would round to 1 and lose Δp.
  const double log_r = std::max(std::log1p(-dp / p_u), std::log(critical_pressure_ratio(k)));
  const double bracket = std::exp(2.0 / k * log_r) * -std::expm1((k - 1.0) / k * log_r);
  return discharge * area * std::sqrt(2.0 * k / (k - 1.0) * p_u * rho_u * bracket);
}

double fabric_leak(double permeability, double area, double p_u, double rho_u, double p_d) {
  const double dp = p_u - p_d;
  if (!(dp > 0.0) || !(rho_u > 0.0)) return 0.0;
  return rho_u * permeability * area * dp;
}

}  // namespace sim::airbag
