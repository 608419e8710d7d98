// Benchmarks the whole solver (sim/solver): RK4 steps per second at h = 1e-4 s of the 12-segment
// SOM-TA Part 572 50th and the 15-segment Hybrid III 50th, in free flight and seated under a
// 16 g pulse with cushion, back and floor contacts (and once with a belt) (each step: 4 evaluations of kinematics,
// contacts, belts, joint resistance and ABA, then the history commit of the accepted step); and
// one whole simulate() of the seated SOM-TA occupant (initial seating, then 0.2 s at 1 g); the
// solver loop per step (a whole simulate() of the free and the seated decks over its steps: k1
// taken from the step before, as the step benchmarks do not); the whole CAMI A83-085 run.
// Decks: tests/data/solver/*.yaml.
#include <benchmark/benchmark.h>

#include "sim/deck/load_deck.h"
#include "sim/multibody/integrator.h"
#include "sim/solver/build_model.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/simulate.h"

namespace {

using namespace sim::solver;

Model model_of(const char* deck) {
  return build_model(sim::load_deck(std::string(SEATSIM_SOURCE_DIR) + "/tests/data/solver/" + deck));
}

constexpr double kStep = 1e-4;      // s, the RK4 step
constexpr long kRestartSteps = 2000;  // 0.2 s: then back to t = 0 (the pulse and contacts repeat)

void steps(benchmark::State& st, const char* deck) {
  const Model m = model_of(deck);
  const State s0 = initial_state(m);  // as placed; the seated decks place the occupant touching
  State s = s0;
  sim::mb::Rk4Integrator rk4(m.tree);
  const sim::mb::AccelerationFn f = [&](double t, const sim::mb::VecX& q, const sim::mb::VecX& v, sim::mb::VecX& vdot) {
    evaluate(m, s, t, q, v);
    vdot = s.qdd;
  };
  long k = 0;
  for (auto _ : st) {
    rk4.step(f, kStep, s.mb);
    accept_step(m, s, kStep);
    if (++k % kRestartSteps == 0) {
      st.PauseTiming();
      s = s0;
      st.ResumeTiming();
    }
    benchmark::DoNotOptimize(s.mb.q.data());
  }
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["nv"] = m.tree.nv;
  st.counters["contacts"] = static_cast<double>(m.contacts.size());
}

void BM_Rk4_Somta12_FreeFlight(benchmark::State& st) { steps(st, "somta50_free.yaml"); }
void BM_Rk4_Somta12_PulseContacts(benchmark::State& st) { steps(st, "somta50_sled.yaml"); }
// The same with a lap-and-shoulder belt (the wrap-path solve of sim/restraint dominates).
void BM_Rk4_Somta12_PulseContactsBelt(benchmark::State& st) { steps(st, "somta50_sled_belted.yaml"); }
void BM_Rk4_Hybrid3_15_FreeFlight(benchmark::State& st) { steps(st, "hybrid3_free.yaml"); }
void BM_Rk4_Hybrid3_15_PulseContacts(benchmark::State& st) { steps(st, "hybrid3_sled.yaml"); }

// A whole run: seating (RK4 at the deck's 1e-4 s until settled), then 0.2 s with every channel
// sampled each 1 ms and a snapshot each 10 ms.
void BM_Simulate_Somta12_Seated_0p2s(benchmark::State& st) {
  const Model m = model_of("somta50_seated.yaml");
  long steps = 0;
  for (auto _ : st) {
    const sim::Recording rec = simulate(m);
    steps = rec.facts.steps;
    benchmark::DoNotOptimize(rec.time.data());
  }
  st.counters["steps"] = static_cast<double>(steps);
}

// The solver loop per step: one whole simulate() (RK4 at 1e-4 s, channels every 1 ms) of the
// free-flying and of the placed-touching seated SOM-TA 50th, timed per accepted step: the
// evaluations, the history commits and the sampling, as a run pays them (issue 23).
void simulate_per_step(benchmark::State& st, const char* deck) {
  const Model m = model_of(deck);
  long steps = 0;
  for (auto _ : st) {
    const sim::Recording rec = simulate(m);
    steps = rec.facts.steps;
    benchmark::DoNotOptimize(rec.time.data());
  }
  st.counters["s/step"] = benchmark::Counter(static_cast<double>(steps),
                                             benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_SolverLoop_Somta12_FreeFlight(benchmark::State& st) { simulate_per_step(st, "somta50_free.yaml"); }
void BM_SolverLoop_Somta12_PulseContacts(benchmark::State& st) { simulate_per_step(st, "somta50_sled.yaml"); }

// The SOM-TA validation case, CAMI A83-085 (samples/cami-a83-085): three 12-segment occupants
// settled for 0.5 s on the coupled FE seat, then the 0.3 s pulse (bs3 capped at 0.1 ms), channels every 0.1 ms.
// The target is well under 1 s on one core.
void BM_Simulate_CamiA83085(benchmark::State& st) {
  const Model m = build_model(sim::load_deck(std::string(SEATSIM_SOURCE_DIR) + "/samples/cami-a83-085/deck.yaml"));
  sim::RunFacts facts;
  for (auto _ : st) {
    const sim::Recording rec = simulate(m);
    facts = rec.facts;
    benchmark::DoNotOptimize(rec.time.data());
  }
  st.counters["steps"] = static_cast<double>(facts.steps);
  st.counters["rejected"] = static_cast<double>(facts.rejected_steps);
  st.counters["lagged_seat_solves"] = static_cast<double>(facts.seat_lagged_solves);
}

BENCHMARK(BM_Rk4_Somta12_FreeFlight);
BENCHMARK(BM_Rk4_Somta12_PulseContacts);
BENCHMARK(BM_Rk4_Somta12_PulseContactsBelt)->MinTime(2.0);
BENCHMARK(BM_Rk4_Hybrid3_15_FreeFlight);
BENCHMARK(BM_Rk4_Hybrid3_15_PulseContacts);
BENCHMARK(BM_SolverLoop_Somta12_FreeFlight)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SolverLoop_Somta12_PulseContacts)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Simulate_Somta12_Seated_0p2s)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Simulate_CamiA83085)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
