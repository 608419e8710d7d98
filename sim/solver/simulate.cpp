#include "sim/solver/simulate.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

#include "sim/core/number_text.h"
#include "sim/core/seconds_since.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/rnea.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/last_evaluation.h"
#include "sim/solver/output_points.h"
#include "sim/solver/recorder.h"
#include "sim/solver/seat_pan.h"
#include "sim/solver/seating.h"
#include "sim/solver/static_collapse.h"
#include "sim/solver/surface_facing.h"

namespace sim::solver {
namespace {

// Called with the state s at each channel sample k (t_k = k·Δt_sample).
using SampleFn = std::function<void(long k)>;

// Whether an adaptive pair steps onto every channel sample instead of sampling its continuous
// extension: when dt_max is at most the channel interval, landing costs at most one shortened step
// per sample (none when dt_max divides it), and a sample at a step's end is the accepted state's
// own evaluation, with the history committed and a quasi-static seat solved at that very time, as
// the fixed-step integrators sample.
bool lands_on_samples(const Model& m) { return m.solver.dt_max <= m.output.channel_interval * (1.0 + 1e-9); }

// Integrates s with the deck's integrator and hands each channel sample to a SampleFn.
//
// dopri5 and bs3 step freely and sample by their continuous extension: a sample inside a step
// sees the history of the step's start, as the stages did, so the channels show the ODE the
// integrator solved (the quasi-static seat too, solved at the accepted steps); unless dt_max
// bounds the step by the channel interval anyway (lands_on_samples). The fixed-step integrators
// (rk4, adams) land on every sample.
class Stepper {
 public:
  Stepper(const Model& m, State& s) : m_(m), s_(s) {
    f_ = [this](double t, const mb::VecX& q, const mb::VecX& v, mb::VecX& vdot) {
      if (!last_evaluation_.holds(t, q, v)) evaluate(m_, s_, t, q, v);
      last_evaluation_.record(t, q, v);
      vdot = s_.qdd;
    };
    accepted_ = [this](const mb::MbState& st) {
      if (adaptive_ && !landing_) emit_samples_inside_step(st.t);
      // The external work by the integrator's quadrature where it has one (rk4, dopri5).
      const std::optional<double> work = adams_ ? std::nullopt : std::optional(st.integral - integral_last_);
      integral_last_ = st.integral;
      // An embedded pair's last stage is its solution: the workspace may hold the accepted state.
      if (last_evaluation_.holds(st))
        accept_evaluated_step(m_, s_, st.t - t_last_, SledMode::Pulse, work);
      else
        accept_step(m_, s_, st.t - t_last_, SledMode::Pulse, work);
      last_evaluation_.record(st.t, st.q, st.v);  // accept_step left the evaluation at the accepted state
      dt_min_ = std::min(dt_min_, st.t - t_last_);
      dt_max_ = std::max(dt_max_, st.t - t_last_);
      t_last_ = st.t;
    };
    const SolverSpec& o = m.solver;
    if (o.integrator == "dopri5" || o.integrator == "bs3") {
      mb::AdaptiveOptions a;
      a.atol = o.atol;
      a.rtol = o.rtol;
      a.h_min = o.dt_min;
      a.h_max = o.dt_max;
      a.h_initial = o.dt;
      adaptive_.emplace(m.tree, a, o.integrator == "bs3" ? mb::bogacki_shampine_32() : mb::dormand_prince_45());
      landing_ = lands_on_samples(m);
    } else if (o.integrator == "adams") {
      // SOM-TA's Adams-Moulton PC, at the fixed step that lands on every channel sample.
      const double dc = m.output.channel_interval;
      mb::AdamsOptions a;
      a.h = a.h_min = a.h_max = dc / std::ceil(dc / o.dt - 1e-9);
      a.atol = o.atol;
      a.rtol = o.rtol;
      adams_.emplace(m.tree, a);
    } else {
      rk4_.emplace(m.tree);
    }
    const mb::IntegrandFn power = [this] { return s_.power; };
    if (adaptive_) adaptive_->set_integrand(power);
    if (rk4_) rk4_->set_integrand(power);
    integral_last_ = s_.mb.integral;
  }

  // Runs samples 1..n at interval dt, calling on_sample with s at each.
  void run(long n, double dt, const SampleFn& on_sample) {
    n_ = n;
    dt_sample_ = dt;
    on_sample_ = on_sample;
    next_ = 1;
    t_last_ = s_.mb.t;
    if (adaptive_ && !landing_) {
      adaptive_->advance(f_, s_.mb, sample_time(n), accepted_);
      return;
    }
    for (; next_ <= n; ++next_) {
      advance_to(sample_time(next_));
      on_sample(next_);
    }
  }

  // The workspace holds the evaluation at s.mb with the history as committed: a sample taken
  // now need not evaluate again.
  bool workspace_current() const { return last_evaluation_.holds(s_.mb); }

  long steps() const { return adaptive_ ? adaptive_->stats().accepted : adams_ ? adams_->stats().accepted : steps_; }
  long rejected() const { return adaptive_ ? adaptive_->stats().rejected : adams_ ? adams_->stats().rejected : 0; }
  double dt_min() const { return dt_min_; }
  double dt_max() const { return dt_max_; }

 private:
  double sample_time(long k) const { return static_cast<double>(k) * dt_sample_; }

  // The samples in (t_last, t_end] of the step just accepted, before its history is committed.
  // The external work at a sample is the committed work plus the step's interpolated integral.
  void emit_samples_inside_step(double t_end) {
    const double t_eps = 1e-12 * std::max(1.0, t_end);  // a sample k·Δt at the step end by round-off
    if (next_ > n_ || sample_time(next_) > t_end + t_eps) return;
    const mb::MbState at_end = s_.mb;
    const double work_committed = s_.work_external;
    last_evaluation_.forget();  // the samples evaluate in the workspace
    for (; next_ <= n_ && sample_time(next_) <= t_end + t_eps; ++next_) {
      adaptive_->interpolate(std::min(sample_time(next_), t_end), s_.mb);
      s_.work_external = work_committed + (s_.mb.integral - integral_last_);
      on_sample_(next_);
    }
    s_.mb = at_end;
    s_.work_external = work_committed;
  }

  // Fixed steps (rk4, adams at fixed step): the largest step <= dt that lands on t_next; an
  // adaptive pair that lands on the samples steps freely up to t_next.
  void advance_to(double t_next) {
    t_last_ = s_.mb.t;
    if (adaptive_) {
      adaptive_->advance(f_, s_.mb, t_next, accepted_);
      return;
    }
    if (adams_) {
      adams_->advance(f_, s_.mb, t_next, accepted_);
      s_.mb.t = t_next;  // a fixed step that divides the sample interval lands on it (to round-off)
      return;
    }
    const double span = t_next - s_.mb.t;
    const long n = std::max(1L, static_cast<long>(std::ceil(span / m_.solver.dt - 1e-9)));
    const double h = span / static_cast<double>(n);
    for (long i = 0; i < n; ++i) {
      rk4_->step(f_, h, s_.mb);
      if (i + 1 == n) s_.mb.t = t_next;  // no drift of the sample grid
      accepted_(s_.mb);
    }
    steps_ += n;
  }

  const Model& m_;
  State& s_;
  mb::AccelerationFn f_;
  mb::AcceptedStepFn accepted_;
  std::optional<mb::EmbeddedRungeKutta> adaptive_;
  std::optional<mb::AdamsMoulton4> adams_;
  std::optional<mb::Rk4Integrator> rk4_;
  SampleFn on_sample_;
  long n_ = 0, next_ = 1;  // samples to take, the next one
  double dt_sample_ = 0.0;
  bool landing_ = false;  // an adaptive pair stepping onto every sample (lands_on_samples)
  LastEvaluation last_evaluation_;  // what the workspace holds
  double t_last_ = 0.0, dt_min_ = 1e300, dt_max_ = 0.0;
  double integral_last_ = 0.0;  // MbState::integral at the last accepted step
  long steps_ = 0;
};

// How the FE seat was coupled, for the manifest: "quasi-static (massless, SOM-TA)" or
// "dynamic: 6.41 kg lumped, explicit substeps ≤ 24.5 µs".
std::string seat_coupling_text(const Model& m, const State& s) {
  if (!m.seat->dynamic) return "quasi-static (massless, SOM-TA)";
  double mass = 0.0;
  for (double n : m.seat->fe.node_mass) mass += n;
  return "dynamic: " + number_text(mass, 3) + " kg lumped, explicit substeps ≤ " + number_text(s.seat_stable_dt * 1e6, 3) +
         " µs";
}

// The integrator and its settings, for the manifest: "bs3 (Bogacki–Shampine 3(2)), rtol 0.0001,
// atol 1e-06, steps ≤ 100 µs, landing on every 100 µs channel sample".
std::string integrator_text(const Model& m) {
  const SolverSpec& o = m.solver;
  const auto us = [](double t) { return number_text(t * 1e6, 6) + " µs"; };
  const std::string sample = us(m.output.channel_interval) + " channel sample";
  if (o.integrator == "dopri5" || o.integrator == "bs3") {
    const std::string name = o.integrator == "bs3" ? "bs3 (Bogacki–Shampine 3(2))" : "dopri5 (Dormand–Prince 5(4))";
    return name + ", rtol " + number_text(o.rtol, 3) + ", atol " + number_text(o.atol, 3) + ", steps ≤ " + us(o.dt_max) +
           ", " +
           (lands_on_samples(m) ? "landing on every " + sample : "channels from its continuous extension");
  }
  if (o.integrator == "adams")
    return "adams (Adams–Moulton 4 predictor–corrector, SOM-TA), fixed step landing on every " + sample;
  return "rk4, fixed step ≤ " + us(o.dt) + " landing on every " + sample;
}

// Thrown by the sample callback when the progress callback asks to stop: it leaves the stepper
// between two samples, so the recording stays whole.
struct StopRequested {};

// Channel samples from one film snapshot to the next (output.film_interval), 0 for none. The deck
// reader checked that the film interval is a whole number of channel intervals: a film snapshot
// is then a channel sample's state, the very state a print snapshot at that time would show, and
// neither the steps nor the channels change.
long film_every(const Model& m) {
  if (m.output.film_interval <= 0.0) return 0;
  return std::max(1L, std::lround(m.output.film_interval / m.output.channel_interval));
}

// Channels need the accelerations and the joint forces of the sampled state.
void prepare_sample(const Model& m, State& s, bool workspace_current = false) {
  if (!workspace_current) evaluate(m, s, s.mb.t, s.mb.q, s.mb.v);
  mb::rnea(m.tree, s.mb.q, s.mb.v, s.qdd, s.f_ext_W, s.data);
}

}  // namespace

std::string stopped_on_request(double t) {
  std::ostringstream s;
  s << "stopped on request at t = " << t << " s";
  return s.str();
}

Recording simulate(const Model& m, const ProgressFn& progress, RunDiagnostics* diagnostics) {
  if (m.seat && m.seat->static_collapse) return simulate_static_collapse(m, progress);
  const auto wall_start = std::chrono::steady_clock::now();
  Recording rec;
  Recorder recorder(m, rec);
  State s = initial_state(m);
  rec.facts.deck_path = m.deck_path;
  rec.facts.deck_hash = m.deck_hash;
  rec.facts.pulse = m.pulse_facts;
  try {
    seat_occupants(m, s, rec.facts);
  } catch (const DivergenceError& e) {
    rec.facts.diverged = true;
    rec.facts.divergence_message = std::string("during initial seating: ") + e.what();
    record_structure(m, s, rec);
    return rec;
  }
  rec.warnings = surfaces_facing_away(m, s);  // first: they say the model is not what was meant
  const double dt_sample = m.output.channel_interval;
  const long nsample = std::lround(std::floor(m.solver.t_end / dt_sample + 1e-9));
  const long print_every = std::max(1L, std::lround(m.output.print_interval / dt_sample));
  const long film_step = film_every(m);
  if (film_step > 0) rec.scene.film_interval = m.output.film_interval;
  update_envelope(m, s, 0.0, s.structure);  // the warped, seated seat at t = 0
  Stepper stepper(m, s);
  prepare_sample(m, s);
  recorder.sample(m, s);
  recorder.snapshot(m, s, /*print=*/true, /*film=*/film_step > 0);
  const long evaluations_before = s.evaluations;
  double energy_scale = std::abs(s.energy0);
  double worst_balance = 0.0;
  try {
    stepper.run(nsample, dt_sample, [&](long k) {
      prepare_sample(m, s, stepper.workspace_current());
      recorder.sample(m, s);
      recorder.snapshot(m, s, k % print_every == 0, film_step > 0 && k % film_step == 0);
      const double e = mechanical_energy(m, s);
      energy_scale = std::max({energy_scale, std::abs(e), std::abs(s.work_external)});
      worst_balance = std::max(worst_balance, std::abs(e - s.energy0 - s.work_external));
      if (progress && k % 50 == 0 && !progress(s.mb.t, m.solver.t_end)) throw StopRequested{};
    });
  } catch (const DivergenceError& e) {
    rec.facts.diverged = true;
    rec.facts.divergence_message = e.what();
  } catch (const StopRequested&) {
    rec.facts.interrupted = true;
    rec.facts.interruption = stopped_on_request(s.mb.t);
  }
  if (progress) (void)progress(s.mb.t, m.solver.t_end);
  if (diagnostics) *diagnostics = {stepper.steps(), s.evaluations - evaluations_before};
  rec.facts.steps = stepper.steps();
  rec.facts.rejected_steps = stepper.rejected();
  rec.facts.seat_lagged_solves = s.seat_lagged_solves;
  if (m.seat) rec.facts.seat_coupling = seat_coupling_text(m, s);
  rec.facts.integrator = integrator_text(m);
  rec.facts.dt_min = stepper.dt_min() < 1e300 ? stepper.dt_min() : 0.0;
  rec.facts.dt_max = stepper.dt_max();
  rec.facts.t_end = s.mb.t;
  rec.facts.energy_error = energy_scale > 0.0 ? worst_balance / energy_scale : 0.0;
  for (const contact::ImpactTracker::Hit& h : s.impacts.hits())
    if (h.body < static_cast<int>(m.contacts.size()))
      rec.facts.impacts.push_back({m.contacts[h.body].name, h.record.time, h.record.approach_speed});
  add_seat_pan_accelerations(m, rec);
  filter_output_points(m, rec);
  record_structure(m, s, rec);
  rec.facts.wall_time = seconds_since(wall_start);
  return rec;
}

}  // namespace sim::solver
