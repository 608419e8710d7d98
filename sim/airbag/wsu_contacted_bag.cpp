#include "sim/airbag/wsu_contacted_bag.h"

#include <algorithm>
#include <cmath>

#include "sim/core/units.h"

namespace sim::airbag {

namespace {
bool driver(const WsuBagParams& p) { return p.variant == WsuVariant::Driver; }
}  // namespace

double wsu_contacted_volume(const WsuBagParams& p, double A1, double H) {
  if (driver(p)) return 4.0 / 3.0 * kPi * A1 * A1 * A1 + 0.5 * kPi * A1 * H * H;
  return kPi * p.length * A1 * A1 + 2.0 * p.length * H * A1;
}

double wsu_volume_by_flat(const WsuBagParams& p, double A1, double H) {
  return (driver(p) ? kPi * H : 2.0 * p.length) * A1;  // D2 · A1
}

double wsu_half_volume_by_gap(const WsuBagParams& p, double A1, double H) {
  if (driver(p)) return 2.0 * kPi * A1 * A1 + 0.25 * kPi * H * H;
  return kPi * p.length * A1 + p.length * H;  // D3
}

double wsu_contacted_membrane(const WsuBagParams& p, double E) { return (driver(p) ? 4.0 : 1.0) * p.h * E; }

double wsu_contacted_mass(const WsuBagParams& p, double A1, const WsuContactedState& s) {
  return wsu_density(p, s.P) * wsu_contacted_volume(p, A1, s.H);
}

double wsu_contacted_invariant(const WsuBagParams& p, double E, double A1, const WsuContactedState& s) {
  return s.P * (2.0 * A1 + s.H) - wsu_contacted_membrane(p, E) * std::log(kPi * A1 + s.H);
}

WsuContactedRates wsu_contacted_rates(const WsuBagParams& p, double E, bool inflating, double A1, double A1_dot,
                                      const WsuContactedState& s) {
  WsuContactedRates r;
  const double k = p.k, P = s.P, H = s.H, Pbar = P + p.p_atm;
  r.inflow = inflating ? p.inflow : 0.0;
  if (P >= p.vent_pressure && P > 0.0)  // D7 · D13, the vent at the bag's radius (2 A1 + H)/2
    r.outflow = p.vent_area * p.discharge *
                std::sqrt(wsu_expansion_factor_squared(p, A1 + 0.5 * H, P) * 2.0 * wsu_density(p, P) * P);
  const double D4 = wsu_contacted_membrane(p, E), D10 = -2.0 * A1_dot;
  const double gas = std::pow(Pbar, 1.0 / k);  // P̄^(1/k)
  const double A2 = gas / Pbar * wsu_contacted_volume(p, A1, H) / k;
  const double A3 = gas * wsu_volume_by_flat(p, A1, H);
  const double A4 = gas * D10 * wsu_half_volume_by_gap(p, A1, H);
  const double meridian = kPi * A1 + H;
  const double A5 = meridian * (2.0 * A1 + H) / D4;
  const double A6 = meridian * P / D4 - 1.0;
  const double D8 = std::pow(p.P0 + p.p_atm, 1.0 / k) / p.rho0 * (r.inflow - r.outflow) + A4;
  const double D9 = (meridian * P / D4 - 0.5 * kPi) * D10;
  r.H_dot = (D9 * A2 - D8 * A5) / (A2 * A6 - A3 * A5);
  r.P_dot = (D8 - A3 * r.H_dot) / A2;
  return r;
}

// The substep: at most 10 µs, and short enough that H changes by at most 5 % of itself (or of
// 1e-3 A1 near H = 0). Right after contact the driver's flat grows as sqrt(t) (it flattens the
// sphere at nearly constant volume: H dH ≈ 4 A1 dA1), a singular start that fixed steps would
// integrate to first order only.
void wsu_contacted_step(const WsuBagParams& p, double E, bool inflating, double A1_from, double A1_to, double dt,
                        WsuContactedState& s, WsuContactedRates* mean) {
  if (mean) *mean = {};
  if (!(dt > 0.0)) return;
  const double A1_dot = (A1_to - A1_from) / dt;
  auto rates = [&](double A1, const WsuContactedState& x) { return wsu_contacted_rates(p, E, inflating, A1, A1_dot, x); };
  auto at = [](const WsuContactedState& x, double a, const WsuContactedRates& k) {
    return WsuContactedState{x.H + a * k.H_dot, x.P + a * k.P_dot};
  };
  for (double t = 0.0; t < dt;) {
    const double A1 = A1_from + A1_dot * t;
    const WsuContactedRates k1 = rates(A1, s);
    const double scale = std::max(std::abs(s.H), 1e-3 * std::abs(A1));
    double h = std::min(dt - t, 1e-5);
    if (std::abs(k1.H_dot) * h > 0.05 * scale) h = 0.05 * scale / std::abs(k1.H_dot);
    if (dt - t - h < 1e-3 * h) h = dt - t;  // no sliver at the end
    const WsuContactedRates k2 = rates(A1 + 0.5 * h * A1_dot, at(s, 0.5 * h, k1));
    const WsuContactedRates k3 = rates(A1 + 0.5 * h * A1_dot, at(s, 0.5 * h, k2));
    const WsuContactedRates k4 = rates(A1 + h * A1_dot, at(s, h, k3));
    s.H += h / 6.0 * (k1.H_dot + 2.0 * k2.H_dot + 2.0 * k3.H_dot + k4.H_dot);
    s.P += h / 6.0 * (k1.P_dot + 2.0 * k2.P_dot + 2.0 * k3.P_dot + k4.P_dot);
    if (mean) {
      mean->inflow += h / dt * (k1.inflow + 2.0 * k2.inflow + 2.0 * k3.inflow + k4.inflow) / 6.0;
      mean->outflow += h / dt * (k1.outflow + 2.0 * k2.outflow + 2.0 * k3.outflow + k4.outflow) / 6.0;
    }
    t += h;
  }
}

double wsu_contact_force(const WsuBagParams& p, const WsuContactedState& s, double G1, double torso_width) {
  if (!(s.H > 0.0)) return 0.0;  // no flat, no contact face (H < 0 is no geometry)
  return 0.25 * kPi * s.P * s.H * G1 * (driver(p) ? s.H : torso_width);
}

}  // namespace sim::airbag
