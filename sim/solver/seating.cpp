#include "sim/solver/seating.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/number_text.h"
#include "sim/multibody/crba.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/kinematics.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/initial_velocity.h"
#include "sim/solver/last_evaluation.h"

namespace sim::solver {
namespace {

// Settling damping: critical for a 2 Hz mode (slow enough that a body a few cm above the
// cushion falls onto it within the settling time: terminal speed g/(2ω) = 0.39 m/s) on each DOF's own inertia, c_i = 2 ω M_ii.
constexpr double kSettleFrequencyHz = 2.0;

// The settling motion is smooth and heavily damped and only its end state matters: an adaptive
// step with loose tolerances (mm and mm/s) and a longer largest step than the crash's (whose
// dt_max resolves impacts).
constexpr double kSettlingMaxStep = 2e-3;        // s
constexpr double kSettlingAtol = 1e-5;           // m, rad, m/s, rad/s
constexpr double kSettlingRtol = 1e-4;
constexpr double kResidualCheckInterval = 0.01;  // s

mb::AdaptiveOptions settling_integrator(const SolverSpec& solver) {
  mb::AdaptiveOptions a;
  a.atol = std::max(kSettlingAtol, solver.atol);
  a.rtol = std::max(kSettlingRtol, solver.rtol);
  a.h_min = std::min(solver.dt_min, solver.dt);
  a.h_max = std::max(kSettlingMaxStep, solver.dt_max);
  a.h_initial = solver.dt;
  return a;
}

mb::VecX settling_damping(const Model& m, const State& s) {
  mb::TreeData d(m.tree);
  mb::forward_kinematics(m.tree, s.mb.q, s.mb.v, d);
  const mb::MatX M = mb::crba(m.tree, d);
  return 2.0 * (2.0 * kPi * kSettleFrequencyHz) * M.diagonal();
}

// The fastest point speed of the occupants' bodies relative to the (frozen) sled, m/s.
double residual_speed(const Model& m, const State& s) {
  double v = 0.0;
  for (int b = 0; b < m.tree.nbody; ++b) v = std::max(v, mb::v_WBo_W(s.data, b).norm());
  return v;
}

// Every occupant rides on the sled at t = 0, with the deck's relative velocities on top: the
// settled posture, the deck's motion.
void give_sled_velocity(const Model& m, State& s) {
  for (size_t o = 0; o < m.occupants.size(); ++o) {
    const int root = m.occupants[o].first_body;
    set_initial_velocity(m, static_cast<int>(o), s.data.X_WB[root].R(), s.data.X_WB[root].p(), s.mb.q, s.mb.v);
  }
}

}  // namespace

void seat_occupants(const Model& m, State& s, RunFacts& facts) {
  bool settle = false;
  double duration = 0.0, residual = 1e300;
  for (const OccupantSpec& o : m.occupant_specs)
    if (o.seating == "settle") {
      settle = true;
      duration = std::max(duration, o.seating_duration);
      residual = std::min(residual, o.seating_residual_speed);
    }
  if (settle) {
    s.mb.v.setZero();
    s.belts_active = false;
    s.seating_damping = settling_damping(m, s);
    // The first stage after an acceptance takes the acceptance's evaluation, and an acceptance
    // at the last stage's state that stage's (the acceptance evaluates at the model's time, the
    // stages at the integrator's: with the sled frozen an evaluation does not depend on it).
    LastEvaluation last;
    const mb::AccelerationFn f = [&](double t, const mb::VecX& q, const mb::VecX& v, mb::VecX& vdot) {
      if (!last.holds(t, q, v)) evaluate(m, s, t, q, v, SledMode::Frozen);
      last.record(t, q, v);
      vdot = s.qdd;
    };
    // Seating happens before t = 0: the integrator's clock runs, the model's stays at t_start.
    const double t_start = s.mb.t;
    double t_prev = 0.0;
    const mb::AcceptedStepFn accepted = [&](const mb::MbState& st) {
      const double t_integrator = st.t;
      const bool evaluated = last.holds(st);
      s.mb.t = t_start;
      if (evaluated) accept_evaluated_step(m, s, t_integrator - t_prev, SledMode::Frozen);
      else accept_step(m, s, t_integrator - t_prev, SledMode::Frozen);
      s.mb.t = t_integrator;
      t_prev = t_integrator;
      last.record(st.t, st.q, st.v);
    };
    mb::EmbeddedRungeKutta dopri(m.tree, settling_integrator(m.solver));
    s.mb.t = 0.0;
    for (double t = 0.0; t < duration;) {
      t = std::min(duration, t + kResidualCheckInterval);
      dopri.advance(f, s.mb, t, accepted);
      // At least 100 ms so a body starting at rest is not taken as settled (it first falls).
      if (t > 0.1 && residual_speed(m, s) < residual) break;
    }
    s.mb.t = t_start;
    const long steps = dopri.stats().accepted;
    facts.pulse["seating"] = "settled in " + std::to_string(steps) + " steps";
    facts.pulse["seating_residual_speed"] = number_text(residual_speed(m, s)) + " m/s";
    s.seating_damping.resize(0);
  }
  give_sled_velocity(m, s);
  fit_belts(m, s);
  if (m.seat && m.seat->dynamic) equilibrate_seat(m, s);
  for (size_t i = 0; i < m.contacts.size(); ++i) facts.initial_loads[m.contacts[i].channel] = s.contact_result[i].force.normal;
  reset_energy_reference(m, s);
}

}  // namespace sim::solver
