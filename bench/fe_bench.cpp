// Benchmark of the seat FE: one quasi-static equilibrium solve of the CAMI A83-085 seat
// (26 nodes, 31 beams + 2 absorbers), as the occupant coupling makes it every step. Target: a
// 0.3 s crash (about 300–3000 coupled steps) well under one second.
#include <cmath>

#include <benchmark/benchmark.h>

#include "sim/fe/static_solver.h"
#include "tests/fe/cami_a83_085_seat.h"

namespace {

using namespace sim::fe;

// Occupant-like loads: per place 170 lb down on the pan and a forward belt load.
Eigen::VectorXd occupant_load(const SeatModel& m, double forward_lb) {
  Eigen::VectorXd load = zero_load(m);
  for (int occ = 0; occ < 3; ++occ) {
    for (int id : cami::kPanNodes[occ]) add_nodal_load(m, load, m.node_index(id), {0, 0, -170 * sim::kPoundForce / 4});
    for (int id : cami::kBeltNodes[occ]) add_nodal_load(m, load, m.node_index(id), {forward_lb * sim::kPoundForce / 2, 0, 0});
  }
  return load;
}

// Each iteration is one step of a 1 ms occupant step: the belt load changes by a few lb.
void QuasiStaticStep(benchmark::State& bench, bool reuse_tangent, bool plastic = true) {
  cami::Options seat_options;
  seat_options.plastic = plastic;
  const SeatModel m = build_seat_model(cami::seat(seat_options));
  SeatState s = initial_state(m);
  solve_equilibrium(m, s, 1e-3, zero_load(m));  // floor warp
  SolveOptions options;
  options.reuse_tangent = reuse_tangent;
  double t = 1e-3;
  int k = 0;
  for (auto _ : bench) {
    t += 1e-3;
    const double forward = 600.0 + 300.0 * std::sin(0.05 * ++k);
    const SolveReport r = solve_equilibrium(m, s, t, occupant_load(m, forward), options);
    benchmark::DoNotOptimize(r.iterations);
  }
  bench.counters["factorisations/step"] = benchmark::Counter(s.tangent_factorisations, benchmark::Counter::kAvgIterations);
}

void BM_SeatQuasiStaticNewton(benchmark::State& bench) { QuasiStaticStep(bench, false); }
void BM_SeatQuasiStaticModifiedNewton(benchmark::State& bench) { QuasiStaticStep(bench, true); }
// The elastic seat, as the CAMI deck runs it (elements flagged elastic).
void BM_SeatQuasiStaticModifiedNewtonElastic(benchmark::State& bench) { QuasiStaticStep(bench, true, false); }

BENCHMARK(BM_SeatQuasiStaticNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SeatQuasiStaticModifiedNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SeatQuasiStaticModifiedNewtonElastic)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
