#pragma once
// A whole run: initial seating, then the crash pulse from t = 0 to t_end, sampled into a
// Recording (channels every channel_interval, snapshots every print_interval).
//
// A diverging solution stops with a diagnostic (time, body, quantity) in RunFacts and keeps what
// was recorded up to then; simulate() does not throw for it. So does a run that is stopped.
#include <functional>
#include <string>

#include "sim/core/recording.h"
#include "sim/solver/model.h"

namespace sim::solver {

// Called now and then with the time reached and the end time (s), for a progress line. Returns
// false to stop the run there (an interrupt): the Recording then ends at the last sample and its
// facts say that it was stopped (RunFacts::interrupted); simulate() does not throw for it.
using ProgressFn = std::function<bool(double t, double t_end)>;

// What RunFacts::interruption says of a run stopped at time t (s).
std::string stopped_on_request(double t);

// What the stepping from t = 0 cost, for tests and benchmarks; never written to an output.
struct RunDiagnostics {
  long steps = 0;        // accepted steps
  long evaluations = 0;  // dynamics evaluations (one ABA each) while stepping: 4 per RK4 step
};

// diagnostics: filled when not null (a static collapse leaves it zero).
Recording simulate(const Model& m, const ProgressFn& progress = {}, RunDiagnostics* diagnostics = nullptr);

}  // namespace sim::solver
