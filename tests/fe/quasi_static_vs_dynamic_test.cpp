// Issue #7 item 8: the seat solved quasi-statically (SOM-TA 3.1, eq. 60, as the solver couples it)
// and the same seat with its own lumped mass under explicit dynamics agree on a slowly loaded case.
// CAMI A83-085 seat (tests/fe/cami_a83_085_seat.h) after its floor warp, elastic elements as SOM-TA
// ran them, both EAs; an occupant-like load at the belt and pan nodes ramped by a half cosine over T.
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "cami_a83_085_seat.h"
#include "sim/core/units.h"
#include "sim/fe/assembly.h"
#include "sim/fe/dynamic_solver.h"
#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"

namespace sim::fe {
namespace {

constexpr double kWarpEnd = 1e-3;  // s, the warp of cami::Options

// Per place: forward at the two lap-belt nodes, down on the four pan nodes (lb).
Eigen::VectorXd occupant_load(const SeatModel& m, double forward_lb, double down_lb) {
  Eigen::VectorXd load = zero_load(m);
  for (int place = 0; place < 3; ++place) {
    for (int id : cami::kBeltNodes[place])
      add_nodal_load(m, load, m.node_index(id), {forward_lb * kPoundForce / 2, 0, 0});
    for (int id : cami::kPanNodes[place]) add_nodal_load(m, load, m.node_index(id), {0, 0, -down_lb * kPoundForce / 4});
  }
  return load;
}

// Smooth ramp 0 → 1 over [0, T]: (1 − cos(π·τ/T))/2, then 1.
double half_cosine(double tau, double T) { return tau >= T ? 1.0 : 0.5 * (1.0 - std::cos(kPi * tau / T)); }

// Angular frequencies (ascending) of M⁻¹·K on the free DoFs, K the symmetric part of the tangent at
// the state's configuration and M the lumped masses. Stroking absorbers (listed) take their loading
// tangent k·h/(k + h) instead of the unloading slope k the committed state reports.
Eigen::VectorXd natural_frequencies(const SeatModel& model, const SeatState& state, const std::vector<int>& stroking = {}) {
  SeatModel m = model;
  for (int a : stroking) {
    AbsorberLaw& law = m.absorber_law[a];
    const double k = law.stiffness, h = law.crush_force.slope(state.absorber_stroke[a]);
    law.stiffness = k * h / (k + h);
    law.crush_force = Table1D({0.0, 1.0}, {1e12, 1e12});  // stays on its elastic (loading) slope
  }
  SeatState s = state;
  // Same force F = k·(δ + s) = k_t·(δ + s') in the stiffened copy (its geometric stiffness F/l):
  // s' = s + F·(1/k_t − 1/k).
  for (int a : stroking)
    s.absorber_stroke[a] += state.absorber_force[a] * (1.0 / m.absorber_law[a].stiffness - 1.0 / model.absorber_law[a].stiffness);
  assemble(m, s, true);
  const int nf = static_cast<int>(m.free_dof.size());
  Eigen::MatrixXd A(nf, nf);
  for (int a = 0; a < nf; ++a)
    for (int b = 0; b < nf; ++b) {
      const int da = m.free_dof[a], db = m.free_dof[b];
      const double ma = da % 6 < 3 ? m.node_mass[da / 6] : m.node_rotary_inertia[da / 6];
      const double mb = db % 6 < 3 ? m.node_mass[db / 6] : m.node_rotary_inertia[db / 6];
      A(a, b) = 0.5 * (s.ws.K(da, db) + s.ws.K(db, da)) / std::sqrt(ma * mb);
    }
  const Eigen::VectorXd w2 = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues();
  return w2.cwiseMax(0.0).cwiseSqrt();
}

// What is compared: both EA strokes and node displacements (node 7: the middle place's belt and pan
// node, x and z; nodes 4 and 26: the tops of the seat back at the aisle and the window), m.
Eigen::VectorXd compared(const SeatModel& m, const SeatState& s) {
  Eigen::VectorXd q(6);
  q << absorber_stroke(s, m.absorber_index(cami::kAisleAbsorber)), absorber_stroke(s, m.absorber_index(cami::kWindowAbsorber)),
      s.node_u_W[m.node_index(7)].x(), s.node_u_W[m.node_index(7)].z(), s.node_u_W[m.node_index(4)].x(),
      s.node_u_W[m.node_index(26)].x();
  return q;
}

struct RampRun {
  double T = 0.0;                // s
  int steps = 0;                 // explicit steps
  std::vector<double> tau;       // checkpoints, fraction of T
  std::vector<Eigen::VectorXd> dynamic, quasi_static;  // compared() at the checkpoints
  Eigen::VectorXd max_rate;      // max |dq/dt| of the quasi-static path, m/s
  double max_error = 0.0;        // max |dynamic − quasi-static| over quantities and checkpoints, m
};

// From the warped equilibrium: (a) step_explicit at the stable step under the ramped load with
// mass-proportional damping c; (b) solve_equilibrium at 64 levels of the same ramp (every
// checkpoint among them). Checkpoints every T/8.
RampRun run_ramp(const SeatModel& m, const SeatState& warped, const Eigen::VectorXd& peak, double T, double dt_stable, double c) {
  constexpr int kLevels = 64, kCheckpoints = 8;
  RampRun run;
  run.T = T;
  run.steps = kLevels * static_cast<int>(std::ceil(T / dt_stable / kLevels));
  const double h = T / run.steps;
  SeatState dyn = warped, stat = warped;
  Eigen::VectorXd q_previous = compared(m, stat);
  run.max_rate = Eigen::VectorXd::Zero(q_previous.size());
  for (int k = 1; k <= run.steps; ++k) {
    const double tau = k * h;
    step_explicit(m, dyn, h, peak * half_cosine(tau, T), c);
    if (k % (run.steps / kLevels) != 0) continue;
    solve_equilibrium(m, stat, kWarpEnd + tau, peak * half_cosine(tau, T));
    const Eigen::VectorXd q = compared(m, stat);
    run.max_rate = run.max_rate.cwiseMax((q - q_previous).cwiseAbs() / (T / kLevels));
    q_previous = q;
    if (k % (run.steps / kCheckpoints) != 0) continue;
    run.tau.push_back(tau / T);
    run.dynamic.push_back(compared(m, dyn));
    run.quasi_static.push_back(q);
    run.max_error = std::max(run.max_error, (run.dynamic.back() - q).cwiseAbs().maxCoeff());
  }
  return run;
}

// Closed form behind the tolerance. A linear oscillator (period T_n, ω = 2π/T_n) whose quasi-static
// response x_qs(t) has a jump Δv in its rate oscillates about x_qs with amplitude Δv/ω (undamped);
// a linear ramp of rise time t_r to x_st has two such jumps (v = x_st/t_r at start and end) and the
// classical dynamic amplification R_d = 1 + |sin(π·t_r/T_n)|/(π·t_r/T_n) (Chopra, Dynamics of
// Structures, ch. 4, step force with finite rise time), i.e. an overshoot ≤ 2·v/ω. A smooth ramp
// has no jump: for the half cosine x_qs = x_st·(1 − cos(πt/T))/2 the exact solution from rest is
//   x − x_qs = x_st·β²/(1 − β²)·(cos ωt − cos(πt/T))/2,  β = T_n/(2T),
// so |x − x_qs| ≤ x_st·β²/(1 − β²) throughout and the residual amplitude after T is
// x_st·β²/(1 − β²)·|cos(πT/T_n)| (derived in docs/seat-fe.md). The seat is a piecewise-linear
// oscillator: each EA's onset of stroking is a jump in the quasi-static rate (the seat softens), two
// onsets make two jumps of at most the largest quasi-static rate, at the softest tangent frequency
// ω_s (both EAs stroking). Hence, per quantity, with light damping only reducing it,
//   |x_dyn − x_qs| ≤ 2·max|ẋ_qs|/ω_s + β_s²/(1 − β_s²)·max|x_qs − x_qs(0)|,  β_s = T_s/(2T).
Eigen::VectorXd ramp_tolerance(const RampRun& run, const Eigen::VectorXd& q0, double omega_s) {
  const double beta = kPi / omega_s / run.T;  // T_s/(2T)
  Eigen::VectorXd range = Eigen::VectorXd::Zero(q0.size());
  for (const Eigen::VectorXd& q : run.quasi_static) range = range.cwiseMax((q - q0).cwiseAbs());
  return 2.0 * run.max_rate / omega_s + beta * beta / (1.0 - beta * beta) * range;
}

TEST(QuasiStaticVsDynamic, CamiSeatAgreesUnderASlowlyRampedOccupantLoad) {
  cami::Options o;
  o.plastic = false;  // elastic structure, as SOM-TA ran the flag-1 elements; the EAs stroke
  const SeatModel m = build_seat_model(cami::seat(o));
  // The seat's own mass, lumped: ρ·A·l₀/2 per beam end (the EAs, absorber elements, carry none).
  double beam_mass = 0.0, node_mass = 0.0;
  for (int e = 0; e < m.nbeam; ++e)
    beam_mass += m.material[m.beam_material[e]].density * m.section[m.beam_section[e]].area * m.beam_length0[e];
  for (int n = 0; n < m.nnode; ++n) node_mass += m.node_mass[n];
  EXPECT_NEAR(node_mass, beam_mass, 1e-12 * beam_mass);
  for (int d : m.free_dof) ASSERT_GT(d % 6 < 3 ? m.node_mass[d / 6] : m.node_rotary_inertia[d / 6], 0.0) << "DoF " << d;

  SeatState warped = initial_state(m);
  solve_equilibrium(m, warped, kWarpEnd, zero_load(m));  // the warp first, as in the test
  const Eigen::VectorXd omega = natural_frequencies(m, warped);
  const double Tn = 2 * kPi / omega(0);
  SeatState scratch = warped;
  const double dt = stable_time_step(m, scratch);
  EXPECT_LE(dt, 0.8 * 2.0 / omega(omega.size() - 1));  // the Gershgorin estimate is conservative

  // 1,500 lb forward and 300 lb down per place: both EAs stroke (aisle from ~68 %, window from
  // ~84 % of the load), the seat ending as a linkage held by the EAs' hardening.
  const Eigen::VectorXd peak = occupant_load(m, 1500, 300);
  SeatState end = warped;
  for (int k = 1; k <= 16; ++k) solve_equilibrium(m, end, kWarpEnd + k * 1e-3, peak * (k / 16.0));
  const int aisle = m.absorber_index(cami::kAisleAbsorber), window = m.absorber_index(cami::kWindowAbsorber);
  ASSERT_GT(absorber_stroke(end, aisle), 0.5 * kInch);
  ASSERT_GT(absorber_stroke(end, window), 0.5 * kInch);
  const double omega_s = natural_frequencies(m, end, {aisle, window})(0);
  ASSERT_LT(omega_s, omega(0));  // stroking softens the seat

  // Light damping: mass-proportional, 2 % of critical at the fundamental (4 % at ω_s).
  const double zeta = 0.02, c = 2.0 * zeta * omega(0);
  const Eigen::VectorXd q0 = compared(m, warped);
  std::vector<RampRun> runs;
  for (double periods : {2.0, 5.0, 20.0}) {
    runs.push_back(run_ramp(m, warped, peak, periods * Tn, dt, c));
    const RampRun& run = runs.back();
    const Eigen::VectorXd tol = ramp_tolerance(run, q0, omega_s);
    for (size_t p = 0; p < run.tau.size(); ++p) {
      const Eigen::VectorXd error = (run.dynamic[p] - run.quasi_static[p]).cwiseAbs();
      for (int i = 0; i < error.size(); ++i)
        EXPECT_LE(error(i), tol(i)) << "T = " << periods << " T_n, tau = " << run.tau[p] << ", quantity " << i;
    }
    // The quasi-static end state does not depend on T (same load): the 64-level path reproduces it.
    // Residual tolerance 1e-8 of the load; the two paths' step sizes differ, so 1e-4 in of stroke.
    EXPECT_NEAR(run.quasi_static.back()(0), absorber_stroke(end, aisle), 1e-4 * kInch);
    std::printf("T = %4.1f T_n = %.4f s, %d steps of %.3g s: max |dyn - qs| %.4f in; at the end strokes %.4f / %.4f in "
                "(qs %.4f / %.4f), node 7 x %.4f in (qs %.4f); tolerance on stroke %.4f in\n",
                periods, run.T, run.steps, run.T / run.steps, run.max_error / kInch, run.dynamic.back()(0) / kInch,
                run.dynamic.back()(1) / kInch, run.quasi_static.back()(0) / kInch, run.quasi_static.back()(1) / kInch,
                run.dynamic.back()(2) / kInch, run.quasi_static.back()(2) / kInch, tol(0) / kInch);
  }
  std::printf("T_n %.4f s (f1 %.2f Hz), stroking T_s %.4f s, stable step %.3g s, seat mass %.3f kg\n", Tn, omega(0) / (2 * kPi),
              2 * kPi / omega_s, dt, node_mass);
  // The difference shrinks as T grows: ~1/T from the onset transients (5 → 20 periods: 4×); at
  // least halved from 5 to 20 periods, and smaller at 5 than at 2.
  EXPECT_LT(runs[1].max_error, runs[0].max_error);
  EXPECT_LT(runs[2].max_error, 0.5 * runs[1].max_error);
}

}  // namespace
}  // namespace sim::fe
