#include "sim/airbag/gas_bag.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/airbag/orifice_flow.h"

namespace sim::airbag {
namespace {

// The integrated quantities of the flow substeps: m, U and the running totals.
using Y = std::array<double, 7>;  // mass, energy, mass_in, mass_out, enthalpy_in, enthalpy_out, heat_lost

// The gas of (m, U) in a bag of free volume V_free: taut at V_free above the ambient pressure,
// else slack at the ambient pressure.
GasState gas_of(const GasProperties& g, double mass, double energy, double V_free) {
  const double V_ambient = (g.k - 1.0) * energy / g.p_ambient;  // the volume it fills at p_ambient
  return {mass, energy, std::min(V_ambient, V_free)};
}

// Which law the rates take: the one the state is in, or slack whatever the state (to integrate
// exactly up to the instant a filling bag becomes taut).
enum class Regime { AsTheStateIs, Slack };

bool is_taut(const GasProperties& g, const Y& y, double V_free) { return (g.k - 1.0) * y[1] / g.p_ambient >= V_free; }

Y rates(const GasBagParams& p, const GasBagState& s, const Y& y, double t, double V_free, Regime regime) {
  const GasProperties& g = p.gas;
  const GasState gas = regime == Regime::Slack ? GasState{y[0], y[1], (g.k - 1.0) * y[1] / g.p_ambient}
                                               : gas_of(g, y[0], y[1], V_free);
  // Forced slack, the flows are those of a bag with no volume limit (at p_ambient).
  const GasBagFlows f = flows_at(p, s, gas, t, regime == Regime::Slack ? std::numeric_limits<double>::infinity() : V_free);
  const double h_in = g.cp() * p.inflator.temperature_at(t - s.t_deploy, g.T_ambient);
  const double h = g.cp() * temperature(g, gas);
  const double de = f.inflow * h_in - f.outflow() * h - f.heat;
  const bool taut = regime == Regime::AsTheStateIs && gas.volume >= V_free;
  // Slack, a k-th of the energy stays in the gas: the rest pushes the atmosphere aside.
  return {f.inflow - f.outflow(), taut ? de : de / g.k, f.inflow, f.outflow(), f.inflow * h_in, f.outflow() * h, f.heat};
}

Y axpy(const Y& y, double a, const Y& k) {
  Y out;
  for (size_t i = 0; i < y.size(); ++i) out[i] = y[i] + a * k[i];
  return out;
}

// Classical RK4 over [t0, t0 + h] at fixed free volume.
Y rk4(const GasBagParams& p, const GasBagState& s, const Y& y, double t0, double h, double V_free,
      Regime regime = Regime::AsTheStateIs) {
  const Y k1 = rates(p, s, y, t0, V_free, regime);
  const Y k2 = rates(p, s, axpy(y, 0.5 * h, k1), t0 + 0.5 * h, V_free, regime);
  const Y k3 = rates(p, s, axpy(y, 0.5 * h, k2), t0 + 0.5 * h, V_free, regime);
  const Y k4 = rates(p, s, axpy(y, h, k3), t0 + h, V_free, regime);
  Y out;
  for (size_t i = 0; i < y.size(); ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

// One substep; a slack bag that becomes taut within it is integrated slack up to the instant it
// fills V_free (bisection on the slack solution) and taut after: the rates change law there, and
// a Runge-Kutta step across the switch would put its energy on the wrong side of p_ambient dV.
Y substep(const GasBagParams& p, const GasBagState& s, const Y& y, double t0, double h, double V_free) {
  const Y y1 = rk4(p, s, y, t0, h, V_free);
  if (is_taut(p.gas, y, V_free) || !is_taut(p.gas, y1, V_free)) return y1;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (is_taut(p.gas, rk4(p, s, y, t0, mid * h, V_free, Regime::Slack), V_free) ? hi : lo) = mid;
  }
  const Y filled = rk4(p, s, y, t0, hi * h, V_free, Regime::Slack);
  return rk4(p, s, filled, t0 + hi * h, (1.0 - hi) * h, V_free);
}

// The committed gas carried along its adiabat p V^k = K to V_free (slack at p_ambient if the
// adiabat falls below it).
GasState along_adiabat(const GasProperties& g, const GasState& c, double V_free) {
  if (!(c.volume > 0.0) || !(c.energy > 0.0)) return c;
  const double K = pressure(g, c) * std::pow(c.volume, g.k);
  const double p_taut = K / std::pow(V_free, g.k);
  GasState out = c;
  out.volume = p_taut >= g.p_ambient ? V_free : std::pow(K / g.p_ambient, 1.0 / g.k);
  out.energy = std::max(p_taut, g.p_ambient) * out.volume / (g.k - 1.0);
  return out;
}

}  // namespace

void GasBagParams::validate() const {
  gas.validate();
  inflator.validate();
  if (!(std::isfinite(full_volume) && full_volume > 0.0)) throw std::invalid_argument("volume: the bag needs a volume > 0");
  if (!(surface_area > 0.0)) throw std::invalid_argument("surface_area: must be > 0");
  double vent_area = 0.0;
  for (const Vent& v : vents) {
    if (!(v.area > 0.0)) throw std::invalid_argument("vents: " + v.name + ": area must be > 0");
    if (!(v.discharge > 0.0 && v.discharge <= 1.0)) throw std::invalid_argument("vents: " + v.name + ": discharge must be in (0, 1]");
    vent_area += v.area;
  }
  if (vent_area >= surface_area) throw std::invalid_argument("vents: their area is not smaller than the bag's surface");
  if (!(permeability >= 0.0)) throw std::invalid_argument("permeability: must be ≥ 0");
  if (!(heat_transfer >= 0.0)) throw std::invalid_argument("heat_transfer: must be ≥ 0");
  if (!(max_substep > 0.0)) throw std::invalid_argument("max_substep: must be > 0");
}

double pressure_at(const GasBagParams& p, const GasBagState& s, double V_free) {
  return pressure(p.gas, along_adiabat(p.gas, s.gas, V_free));
}

GasState gas_at(const GasBagParams& p, const GasBagState& s, double V_free) { return along_adiabat(p.gas, s.gas, V_free); }

GasBagFlows flows_at(const GasBagParams& p, const GasBagState& s, const GasState& gas, double t, double V_free) {
  const GasProperties& g = p.gas;
  GasBagFlows f;
  if (s.deployed) f.inflow = p.inflator.mass_flow_at(t - s.t_deploy);
  if (!(gas.mass > 0.0)) return f;
  // A slack bag is at the ambient pressure by construction: the vents and fabric carry nothing.
  const double pr = gas.volume >= V_free ? pressure(g, gas) : g.p_ambient;
  const double rho = density(gas);
  for (const Vent& v : p.vents)
    if (pr - g.p_ambient >= v.open_pressure) f.vent += orifice_mass_flow(v.discharge, v.area, g.k, pr, rho, g.p_ambient);
  f.leak = fabric_leak(p.permeability, p.surface_area, pr, rho, g.p_ambient);
  f.heat = p.heat_transfer * p.surface_area * (temperature(g, gas) - g.T_ambient);
  return f;
}

void deploy(GasBagState& s, double t) {
  if (s.deployed) return;
  s.deployed = true;
  s.t_deploy = t;
}

void commit(const GasBagParams& p, GasBagState& s, double t, double dt, double V_free) {
  s.gas = along_adiabat(p.gas, s.gas, V_free);
  if (!s.deployed || s.t_deploy >= t) return;
  const double t0 = std::max(t - dt, s.t_deploy);
  const int n = std::max(1, static_cast<int>(std::ceil((t - t0) / p.max_substep)));
  const double h = (t - t0) / n;
  Y y{s.gas.mass, s.gas.energy, s.mass_in, s.mass_out, s.enthalpy_in, s.enthalpy_out, s.heat_lost};
  for (int i = 0; i < n; ++i) y = substep(p, s, y, t0 + i * h, h, V_free);
  s.gas = gas_of(p.gas, std::max(0.0, y[0]), std::max(0.0, y[1]), V_free);
  s.mass_in = y[2];
  s.mass_out = y[3];
  s.enthalpy_in = y[4];
  s.enthalpy_out = y[5];
  s.heat_lost = y[6];
}

}  // namespace sim::airbag
