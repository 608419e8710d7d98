#include "sim/airbag/wsu_bag.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sim::airbag {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
}

constexpr double kSubstep = 1e-5;  // s, the free bag's RK4 substep

double modulus(const WsuAirbagParams& p, const WsuBagState& s) { return s.econ ? p.rebound_modulus : p.bag.E; }

// G1 of (2.3-c): the torso's travel along the axis since contact over C_T, at most 1 (A6).
double onset(const WsuAirbagParams& p, const WsuBagState& s, const Eigen::Vector3d& x_T) {
  return std::min(std::abs((x_T - s.x_tau).dot(p.axis)) / p.torso_half_depth, 1.0);
}

// A1 at torso position x_T and column travel s (before or after rebound).
double half_gap(const WsuAirbagParams& p, const WsuBagState& s, const Eigen::Vector3d& x_T, double travel) {
  if (s.rebounding) {
    const Eigen::Vector3d d = x_T - s.x_R;
    const double D15 = (d.dot(p.axis) < 0.0 ? -1.0 : 1.0) * d.norm();
    return s.A1R - 0.5 * D15;
  }
  return s.R_tau - 0.5 * (x_T - s.x_tau).norm() + 0.5 * travel;
}

// Inflation over the step (t − dt, t] as the free bag has it: on when the step's midpoint is.
bool inflating(const WsuAirbagParams& p, double t, double dt) {
  const double mid = t - 0.5 * dt;
  return mid >= p.bag.t_begin && mid < p.bag.t_inflow_end;
}

void advance_free(const WsuAirbagParams& p, WsuBagState& s, double t, const Eigen::Vector3d& x_T,
                  const std::function<bool(double)>& touching) {
  const double span = t - s.free.t;
  if (span > 0.0) {
    const int n = std::max(1, static_cast<int>(std::ceil(span / kSubstep)));
    for (int i = 0; i < n; ++i) wsu_free_step(p.bag, s.free, span / n);
    s.free.t = t;  // no drift from n additions
  }
  const WsuFreeRates r = wsu_free_rates(p.bag, s.free);
  s.inflow = r.inflow;
  s.outflow = r.outflow;
  if (t < p.bag.t_begin) return;
  s.phase = WsuPhase::Free;
  if (!touching(s.free.R)) return;
  s.phase = WsuPhase::Contacted;  // 2.2 → 2.3, for good
  s.t_contact = t;
  s.R_tau = s.A1 = s.free.R;
  s.contacted = {0.0, s.free.P};
  s.x_tau = x_T;
}

// One trial of the contacted step with the bag taking α of the movement: the state, A1 and column
// travel it ends at, and its force (+∞ when it would bottom).
struct Trial {
  WsuContactedState state;
  WsuContactedRates mean;
  double A1 = 0.0, travel = 0.0, force = 0.0;
  bool bottoms = false;
};

Trial trial(const WsuAirbagParams& p, const WsuBagState& s, double t, double dt, const Eigen::Vector3d& x_T, double alpha) {
  Trial r;
  const double increase = std::max((x_T - s.x_tau).norm() - (s.x_prev - s.x_tau).norm(), 0.0);
  r.travel = s.collapsing ? std::min(s.travel + (1.0 - alpha) * increase, p.max_collapse) : s.travel;
  r.A1 = half_gap(p, s, x_T, r.travel);
  if (!(r.A1 > 0.0)) {
    r.bottoms = true;
    r.force = std::numeric_limits<double>::infinity();
    return r;
  }
  r.state = s.contacted;
  wsu_contacted_step(p.bag, modulus(p, s), inflating(p, t, dt), s.A1, r.A1, dt, r.state, &r.mean);
  r.force = wsu_contact_force(p.bag, r.state, onset(p, s, x_T), p.torso_width);
  return r;
}

void start_rebound_if_moving_away(const WsuAirbagParams& p, WsuBagState& s, const Eigen::Vector3d& x_T) {
  if (s.rebounding || (x_T - s.x_prev).dot(p.axis) >= 0.0) return;
  s.rebounding = true;
  s.x_R = s.x_prev;
  s.A1R = s.A1;
  if (s.collapsing) s.collapse_over = true;
  s.collapsing = false;
  if (p.modulus_switch == WsuModulusSwitch::AtRebound) s.econ = true;
}

void advance_contacted(const WsuAirbagParams& p, WsuBagState& s, double t, double dt, const Eigen::Vector3d& x_T) {
  start_rebound_if_moving_away(p, s, x_T);
  Trial r = trial(p, s, t, dt, x_T, 1.0);
  s.alpha = 1.0;
  s.alpha_iterations = 0;
  s.alpha_converged = true;
  if (!s.collapsing && !s.rebounding && !s.collapse_over && r.force > p.collapse_force) {
    s.collapsing = true;  // 2.5 starts at the step whose force would pass FMAX
    if (p.modulus_switch == WsuModulusSwitch::AtCollapse) s.econ = true;
  }
  if (s.collapsing) {
    const ColumnSplit split = split_torso_movement(
        [&](double alpha) { return trial(p, s, t, dt, x_T, alpha).force; }, p.collapse_force, p.force_tolerance);
    r = trial(p, s, t, dt, x_T, split.alpha);
    s.alpha = split.alpha;
    s.alpha_iterations = split.iterations;
    s.alpha_converged = split.converged;
    if (r.travel >= p.max_collapse) {
      s.collapsing = false;  // the column has bottomed: the bag alone from now on
      s.collapse_over = true;
    }
  }
  if (r.bottoms) {  // 2.4, from the force the bag had last
    s.phase = WsuPhase::Bottomed;
    s.force_bottom = s.force;
    s.x_B = x_T;
    s.travel = r.travel;
    s.inflow = s.outflow = 0.0;
    return;
  }
  s.contacted = r.state;
  s.A1 = r.A1;
  s.travel = r.travel;
  s.force = r.force;
  s.inflow = r.mean.inflow;
  s.outflow = r.mean.outflow;
  if (s.contacted.P < 0.0) {  // §2.7: the contacted model turns off
    s.phase = WsuPhase::Off;
    s.force = 0.0;
  }
}

// Bottomed until the torso has moved back far enough for A1 > 0; the gas (P, H) is held meanwhile
// (ASSUMED: the report does not say how the bag leaves 2.4).
void advance_bottomed(const WsuAirbagParams& p, WsuBagState& s, const Eigen::Vector3d& x_T) {
  start_rebound_if_moving_away(p, s, x_T);
  const double A1 = half_gap(p, s, x_T, s.travel);
  if (A1 > 0.0) {
    s.phase = WsuPhase::Contacted;
    s.A1 = A1;
  }
  s.force = wsu_force_now(p, s, x_T);
}

}  // namespace

void WsuAirbagParams::validate() const {
  bag.validate();
  require(rebound_modulus > 0.0, "ECON", "the membrane's rebound modulus must be > 0");
  require(torso_half_depth > 0.0, "C_T", "the half depth of the torso must be > 0");
  require(bag.variant == WsuVariant::Driver || torso_width > 0.0, "lambda", "a passenger bag needs the torso's width");
  require(bottomed_stiffness >= 0.0, "k_B", "the bottomed bag's stiffness must be ≥ 0");
  require(max_collapse >= 0.0, "CDMAX", "the column's collapse distance must be ≥ 0");
  require(collapse_force > 0.0, "FMAX", "the column's collapse load must be > 0");
  require(force_tolerance > 0.0, "FOREPS", "the force tolerance must be > 0");
  require(std::abs(axis.norm() - 1.0) < 1e-9, "axis", "the axis must be a unit vector");
}

WsuBagState wsu_initial(const WsuAirbagParams& p) {
  WsuBagState s;
  s.free = wsu_initial_state(p.bag);
  s.A1 = s.free.R;
  return s;
}

void wsu_commit(const WsuAirbagParams& p, WsuBagState& s, double t, double dt, const Eigen::Vector3d& x_T,
                const std::function<bool(double R)>& touching) {
  switch (s.phase) {
    case WsuPhase::Inactive:
    case WsuPhase::Free: advance_free(p, s, t, x_T, touching); break;
    case WsuPhase::Contacted: advance_contacted(p, s, t, dt, x_T); break;
    case WsuPhase::Bottomed: advance_bottomed(p, s, x_T); break;
    case WsuPhase::Off: s.inflow = s.outflow = 0.0; break;
  }
  s.x_prev = x_T;
}

double wsu_force_now(const WsuAirbagParams& p, const WsuBagState& s, const Eigen::Vector3d& x_T) {
  if (s.phase == WsuPhase::Contacted) return wsu_contact_force(p.bag, s.contacted, onset(p, s, x_T), p.torso_width);
  if (s.phase == WsuPhase::Bottomed)
    return std::max(0.0, s.force_bottom + p.bottomed_stiffness * (x_T - s.x_B).dot(p.axis));
  return 0.0;
}

double wsu_radius(const WsuBagState& s) { return s.t_contact < 0.0 ? s.free.R : s.R_tau; }

double wsu_gauge_pressure(const WsuBagState& s) { return s.t_contact < 0.0 ? s.free.P : s.contacted.P; }

double wsu_volume(const WsuAirbagParams& p, const WsuBagState& s) {
  return s.t_contact < 0.0 ? p.bag.volume(s.free.R) : wsu_contacted_volume(p.bag, s.A1, s.contacted.H);
}

double wsu_mass(const WsuAirbagParams& p, const WsuBagState& s) {
  return wsu_density(p.bag, wsu_gauge_pressure(s)) * wsu_volume(p, s);
}

}  // namespace sim::airbag
