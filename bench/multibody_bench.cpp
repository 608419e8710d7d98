// Benchmarks sim/multibody: RK4 steps per second at h = 1e-4 s for the 12-segment SOM-TA-like and
// the 15-segment Hybrid III-like sample trees, in free flight, with a forcing (point forces on
// head and feet, a spring-damper on every joint DOF, one ABA per stage) and under a 16 g pulse on
// the root (tests/multibody/root_pulse.h); the same trees in MuJoCo (below).
#include <benchmark/benchmark.h>

#include <memory>

#include "tests/multibody/root_pulse.h"

#include "sim/multibody/aba.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/multibody/rotation.h"
#include "sim/multibody/sample_trees.h"

namespace {

using namespace sim::mb;

void run(benchmark::State& state, const Tree& t, bool forced) {
  TreeData d(t);
  VecX tau = VecX::Zero(t.nv);
  BodyForces f_ext;
  const int head = t.body("head");
  const int foot = t.nbody - 1;
  const AccelerationFn f = [&](double time, const VecX& q, const VecX& v, VecX& a) {
    if (forced) {
      forward_kinematics(t, q, v, d);
      f_ext.assign(t.nbody, Force::Zero());
      add_point_force_W(t, f_ext, head, point_position_W(d, head, Vec3(0.05, 0, 0.1)), Vec3(200 * std::sin(40 * time), 0, 30));
      add_point_force_W(t, f_ext, foot, point_position_W(d, foot, Vec3(0.05, 0, -0.05)), Vec3(-50, 10, 100));
      tau = -20.0 * v;  // joint damping on every DOF (the root's too: a "pulse" drag)
      tau.head<6>().setZero();
      a = aba(t, q, v, tau, f_ext, d);
    } else {
      a = aba(t, q, v, tau, {}, d);
    }
  };
  MbState s{0.0, tree_neutral(t), VecX::Constant(t.nv, 0.3)};
  Rk4Integrator rk(t);
  for (auto _ : state) {
    rk.step(f, 1e-4, s);
    benchmark::DoNotOptimize(s.q.data());
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["nv"] = t.nv;
}

// Under the 16 g root pulse, from the random state the MuJoCo comparison starts at; restarted
// every 0.3 s (3,000 steps) so that the timed steps are those of the compared trajectory.
void run_pulse(benchmark::State& state, const Tree& t) {
  const oracle::RootPulse pulse;
  VecX q0, v0;
  oracle::random_state(t, 1, q0, v0);
  auto sim = std::make_unique<oracle::SeatsimRk4>(t, q0, v0, &pulse);
  int n = 0;
  for (auto _ : state) {
    if (n++ == 3000) {
      state.PauseTiming();
      sim = std::make_unique<oracle::SeatsimRk4>(t, q0, v0, &pulse);
      n = 1;
      state.ResumeTiming();
    }
    sim->step(1e-4);
    benchmark::DoNotOptimize(sim->state().q.data());
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Rk4_Somta12_FreeFlight(benchmark::State& st) { run(st, sample_somta_tree(), false); }
void BM_Rk4_Somta12_Forced(benchmark::State& st) { run(st, sample_somta_tree(), true); }
void BM_Rk4_Hybrid3_15_FreeFlight(benchmark::State& st) { run(st, sample_hybrid3_tree(), false); }
void BM_Rk4_Hybrid3_15_Forced(benchmark::State& st) { run(st, sample_hybrid3_tree(), true); }
void BM_Rk4_Somta12_Pulse(benchmark::State& st) { run_pulse(st, sample_somta_tree()); }
void BM_Rk4_Hybrid3_15_Pulse(benchmark::State& st) { run_pulse(st, sample_hybrid3_tree()); }

// One ABA call alone, for scale.
void BM_Aba_Hybrid3_15(benchmark::State& st) {
  const Tree t = sample_hybrid3_tree();
  TreeData d(t);
  const VecX q = tree_neutral(t), v = VecX::Constant(t.nv, 0.3), tau = VecX::Zero(t.nv);
  for (auto _ : st) benchmark::DoNotOptimize(aba(t, q, v, tau, {}, d).data());
}

// ---- MuJoCo comparison (libmujoco-dev), loaded at run time so the bench needs no CMake change ----
// The same tree is written as MJCF (free -> freejoint, ball and flexion-torsion -> ball, cardan ->
// hinges x, y′, z″ in one body, hinge/slider as such), the accelerations are compared at a random
// state, the 0.3 s trajectories (3,000 RK4 steps of 1e-4 s from one random state, in free flight or
// under the root pulse: tests/multibody/mujoco_trajectory.h) are compared in seatsim's
// coordinates, and mj_step with MuJoCo's RK4 at 1e-4 s is timed along that trajectory.
#if __has_include(<mujoco/mujoco.h>)
}  // namespace
#include <cstdio>
#include <random>

#include "tests/multibody/mujoco_trajectory.h"
namespace {
using namespace sim::mb::oracle;

void mujoco_compare(benchmark::State& state, const Tree& t, bool pulsed) {
  MuJoCo mj;
  if (!mj.ok()) {
    state.SkipWithError("libmujoco.so.2.2.2 not found");
    return;
  }
  std::string err;
  mjModel* m = load_model(mj, t, "bench" + std::to_string(t.nbody), err);
  if (!m) {
    state.SkipWithError(err.c_str());
    return;
  }
  mjData* d = mj.makeData(m);
  // Accelerations at a random state: seatsim ABA vs MuJoCo mj_forward.
  VecX q, v;
  random_state(t, 1, q, v);
  TreeData td(t);
  const VecX qdd = aba(t, q, v, VecX::Zero(t.nv), {}, td);
  to_mujoco(t, q, v, d);
  mj.forward(m, d);
  const double diff = (from_mujoco_qacc(t, q, v, d) - qdd).cwiseAbs().maxCoeff();
  // The trajectories from that state.
  const RootPulse pulse;
  const RootPulse* load = pulsed ? &pulse : nullptr;
  const TrajectoryComparison traj = compare_trajectories(mj, m, d, t, q, v, 1e-4, 3000, load);
  // Timed: mj_step along the same trajectory, restarted every 0.3 s.
  auto sim = std::make_unique<MujocoRk4>(mj, m, d, t, q, v, 1e-4, load);
  int n = 0;
  for (auto _ : state) {
    if (n++ == 3000) {
      state.PauseTiming();
      sim = std::make_unique<MujocoRk4>(mj, m, d, t, q, v, 1e-4, load);
      n = 1;
      state.ResumeTiming();
    }
    sim->step();
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["max|qdd-mj|"] = diff;
  state.counters["max|qdd|"] = qdd.cwiseAbs().maxCoeff();
  state.counters["0.3s max|dq|"] = traj.worst.q;  // rad or m, in the chart at seatsim's state
  state.counters["0.3s max|dv|"] = traj.worst.v;  // rad/s or m/s
  state.counters["max|v|"] = traj.max_abs_v;
  mj.deleteData(d);
  mj.deleteModel(m);
}

void BM_MuJoCo_Rk4_Somta12_FreeFlight(benchmark::State& st) { mujoco_compare(st, sample_somta_tree(), false); }
void BM_MuJoCo_Rk4_Hybrid3_15_FreeFlight(benchmark::State& st) { mujoco_compare(st, sample_hybrid3_tree(), false); }
void BM_MuJoCo_Rk4_Somta12_Pulse(benchmark::State& st) { mujoco_compare(st, sample_somta_tree(), true); }
void BM_MuJoCo_Rk4_Hybrid3_15_Pulse(benchmark::State& st) { mujoco_compare(st, sample_hybrid3_tree(), true); }
BENCHMARK(BM_MuJoCo_Rk4_Somta12_FreeFlight);
BENCHMARK(BM_MuJoCo_Rk4_Hybrid3_15_FreeFlight);
BENCHMARK(BM_MuJoCo_Rk4_Somta12_Pulse);
BENCHMARK(BM_MuJoCo_Rk4_Hybrid3_15_Pulse);
#endif

BENCHMARK(BM_Rk4_Somta12_FreeFlight);
BENCHMARK(BM_Rk4_Somta12_Forced);
BENCHMARK(BM_Rk4_Hybrid3_15_FreeFlight);
BENCHMARK(BM_Rk4_Hybrid3_15_Forced);
BENCHMARK(BM_Rk4_Somta12_Pulse);
BENCHMARK(BM_Rk4_Hybrid3_15_Pulse);
BENCHMARK(BM_Aba_Hybrid3_15);

}  // namespace

BENCHMARK_MAIN();
