#include "sim/solver/static_collapse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/core/seconds_since.h"
#include "sim/fe/static_solver.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/recorder.h"
#include "sim/solver/simulate.h"

namespace sim::solver {
namespace {

// One increment of the path: the driven DoF's target, and whether its leg pushes on in the first
// leg's direction (only such a leg can pass a limit point; a leg back unloads, and its falling
// load is springback).
struct Increment {
  double target = 0.0;
  bool pushing = true;
};

// Each leg of c.targets from the last one's end (the first from `start`) in c.steps equal increments.
std::vector<Increment> path_increments(const SeatCouplingModel::StaticCollapse& c, double start) {
  std::vector<Increment> out;
  double leg_start = 0.0;
  for (double leg_end : c.targets) {
    const bool pushing = (leg_end - leg_start) * c.targets.front() > 0.0;
    for (int i = 1; i <= c.steps; ++i) out.push_back({start + leg_start + (leg_end - leg_start) * i / c.steps, pushing});
    leg_start = leg_end;
  }
  return out;
}

}  // namespace

Recording simulate_static_collapse(const Model& m, const ProgressFn& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SeatCouplingModel::StaticCollapse& c = *m.seat->static_collapse;
  Recording rec;
  Recorder recorder(m, rec);
  State s = initial_state(m);  // the floor warp is applied here
  rec.facts.deck_path = m.deck_path;
  rec.facts.deck_hash = m.deck_hash;
  const double start = fe::dof_value(m.seat->fe, *s.seat, c.control_dof);
  const std::vector<Increment> increments = path_increments(c, start);
  const int n = static_cast<int>(increments.size());
  const double dt = m.solver.t_end / n;  // pseudo-time per increment
  const long print_every = std::max(1L, std::lround(m.output.print_interval / dt));
  RunFacts::StaticCollapse result;
  result.control = c.control;
  result.limit_load_unit = c.reference_unit;
  result.limit_load_factor = -std::numeric_limits<double>::infinity();
  auto record = [&](int k) {
    s.mb.t = k * dt;
    evaluate(m, s, s.mb.t, s.mb.q, s.mb.v);
    recorder.sample(m, s);
    update_envelope(m, s, s.mb.t, s.structure);
    if (k % print_every == 0 || k == n) recorder.snapshot(m, s);
  };
  record(0);
  fe::SolveOptions options;
  try {
    for (int k = 1; k <= n; ++k) {
      const Increment& inc = increments[k - 1];
      const fe::LoadPath path = fe::solve_displacement_control(m.seat->fe, *s.seat, c.reference_load, c.control_dof,
                                                               {inc.target}, options);
      s.static_load_factor = path.points.back().load_factor;
      if (s.static_load_factor > result.limit_load_factor) {
        result.limit_load_factor = s.static_load_factor;
        result.control_at_limit = inc.target;
      } else if (inc.pushing && s.static_load_factor < result.limit_load_factor * (1.0 - 1e-6)) {
        result.limit_passed = true;
      }
      record(k);
      if (progress && !progress(k * dt, m.solver.t_end)) {
        rec.facts.interrupted = true;
        rec.facts.interruption = stopped_on_request(k * dt);
        break;
      }
    }
  } catch (const DivergenceError& e) {
    rec.facts.diverged = true;
    rec.facts.divergence_message = std::string("static analysis: ") + e.what();
  }
  if (!std::isfinite(result.limit_load_factor)) result.limit_load_factor = 0.0;
  result.limit_load = result.limit_load_factor * c.reference_resultant;
  rec.facts.static_collapse = result;
  rec.facts.steps = static_cast<long>(rec.time.size()) - 1;
  rec.facts.t_end = s.mb.t;
  record_structure(m, s, rec);
  rec.facts.wall_time = seconds_since(wall_start);
  return rec;
}

}  // namespace sim::solver
