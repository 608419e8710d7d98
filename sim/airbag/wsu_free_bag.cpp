#include "sim/airbag/wsu_free_bag.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.h"

namespace sim::airbag {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
}

}  // namespace

namespace {

// The rates at s with inflation on or off as at time t_switch (the inflow is a step function of
// time: a Runge-Kutta step uses the value of its own interval in every stage).
WsuFreeRates rates_at(const WsuBagParams& p, const WsuFreeState& s, double t_switch);

}  // namespace

void WsuBagParams::validate() const {
  require(rho0 > 0.0, "rho0", "the initial gas density must be > 0");
  require(R0 > 0.0, "R0", "the initial radius must be > 0");
  require(h > 0.0 && E > 0.0, "h, E", "the membrane's thickness and modulus must be > 0");
  require(k > 1.0, "k", "the ratio of specific heats must be > 1");
  require(inflow >= 0.0, "C", "the inflow must be ≥ 0");
  require(t_inflow_end >= t_begin, "TIEG", "inflation must end after it begins (TBEG)");
  require(variant == WsuVariant::Driver || length > 0.0, "L", "a passenger bag needs its length");
  require(vent_area >= 0.0 && discharge >= 0.0, "A, B", "the vent area and discharge must be ≥ 0");
  require(P0 + p_atm > 0.0, "P0", "the initial absolute pressure must be > 0");
}

double WsuBagParams::membrane() const { return variant == WsuVariant::Driver ? 2.0 * h * E : h * E; }

double WsuBagParams::volume(double R) const {
  return variant == WsuVariant::Driver ? 4.0 / 3.0 * kPi * R * R * R : kPi * length * R * R;
}

WsuFreeState wsu_initial_state(const WsuBagParams& p) { return {0.0, p.R0, p.P0}; }

double wsu_density(const WsuBagParams& p, double P) { return p.rho0 * std::pow((P + p.p_atm) / (p.P0 + p.p_atm), 1.0 / p.k); }

double wsu_gas_mass(const WsuBagParams& p, const WsuFreeState& s) { return wsu_density(p, s.P) * p.volume(s.R); }

double wsu_expansion_factor_squared(const WsuBagParams& p, double R, double P) {
  const double k = p.k;
  const double x = -std::log1p(P / p.p_atm);              // log B6
  const double B6_2k = std::exp(2.0 / k * x);             // B6^(2/k)
  const double B7 = p.vent_area * p.vent_area / (kPi * kPi * R * R * R * R);
  // (1 − B6^((k−1)/k)) / (1 − B6) by expm1: (k−1)/k at P = 0 instead of 0/0.
  const double ratio = x == 0.0 ? (k - 1.0) / k : std::expm1((k - 1.0) / k * x) / std::expm1(x);
  return k / (k - 1.0) * B6_2k * ratio * (1.0 - B7) / (1.0 - B7 * B6_2k);
}

WsuFreeRates wsu_free_rates(const WsuBagParams& p, const WsuFreeState& s) { return rates_at(p, s, s.t); }

namespace {

WsuFreeRates rates_at(const WsuBagParams& p, const WsuFreeState& s, double t_switch) {
  WsuFreeRates r;
  if (t_switch < p.t_begin) return r;
  const double k = p.k, P = s.P, R = s.R, Pbar = P + p.p_atm, Pbar0 = p.P0 + p.p_atm;
  r.inflow = t_switch < p.t_inflow_end ? p.inflow : 0.0;
  if (P >= p.vent_pressure && P > 0.0)
    r.outflow = p.vent_area * p.discharge * std::sqrt(wsu_expansion_factor_squared(p, R, P) * 2.0 * wsu_density(p, P) * P);
  const double B8 = p.membrane(), B2 = p.volume(R), B3 = p.variant == WsuVariant::Driver ? 4.0 * R : 2.0 * p.length;
  const double B4 = R / B8, B5 = P / B8 - 1.0 / R;
  const double denominator = -(B2 / k) * std::pow(Pbar, 1.0 / k - 1.0) * (B5 / B4) + kPi * B3 * R * std::pow(Pbar, 1.0 / k);
  r.R_dot = std::pow(Pbar0, 1.0 / k) / p.rho0 * (r.inflow - r.outflow) / denominator;
  r.P_dot = -(B5 / B4) * r.R_dot;
  return r;
}

}  // namespace

// A step that ends at TIEG inflates throughout; TBEG and TIEG off the step grid are resolved to
// the step holding them (first order there).
void wsu_free_step(const WsuBagParams& p, WsuFreeState& s, double dt) {
  const double t_switch = s.t + 0.5 * dt;
  auto at = [&](const WsuFreeState& base, double a, const WsuFreeRates& k) {
    return WsuFreeState{base.t + a, base.R + a * k.R_dot, base.P + a * k.P_dot};
  };
  const WsuFreeRates k1 = rates_at(p, s, t_switch);
  const WsuFreeRates k2 = rates_at(p, at(s, 0.5 * dt, k1), t_switch);
  const WsuFreeRates k3 = rates_at(p, at(s, 0.5 * dt, k2), t_switch);
  const WsuFreeRates k4 = rates_at(p, at(s, dt, k3), t_switch);
  s.R += dt / 6.0 * (k1.R_dot + 2.0 * k2.R_dot + 2.0 * k3.R_dot + k4.R_dot);
  s.P += dt / 6.0 * (k1.P_dot + 2.0 * k2.P_dot + 2.0 * k3.P_dot + k4.P_dot);
  s.t += dt;
}

}  // namespace sim::airbag
