#pragma once
// Time integrators for the (q, v) state of a Tree, on the configuration manifold.
//
// The ODE is q̇ = "v" (through each joint's chart), v̇ = f(t, q, v), where f is the caller's
// acceleration callback (ABA plus contacts, belts, joint resistance...). Every Runge-Kutta stage
// is written in the chart centred at the step's start q_n (joint.h):
//     q_i = q_n ⊕ Δ_i,   Δ_i = h Σ_j a_ij K_j,   K_j = chart_rate(Δ_j, V_j)
// which is an ordinary ODE in R^nv, so each method keeps its classical order on SO(3)
// (Runge-Kutta-Munthe-Kaas) and quaternions stay unit by construction.
//
//   Rk4Integrator               classical 4th-order RK, fixed step
//   SymplecticEuler             v += h f(q, v); q ⊕= h v_new. First order, symplectic
//   EmbeddedRungeKutta          embedded pairs with FSAL (dopri5 5(4), bs3 3(2)), adaptive step,
//                               mixed error norm
//   AdamsMoulton4               SOM-TA's method (somta digest §6.4, eqs. 100-101): 4th-order
//                               Adams-Bashforth predictor, Adams-Moulton corrector (PECE), RK4 start,
//                               step halved/doubled on |y_P − y_C| against the bounds
#include <functional>

#include "sim/multibody/configuration.h"

namespace sim::mb {

struct MbState {
  double t = 0.0;  // time [s]
  VecX q;          // (nq) configuration
  VecX v;          // (nv) velocities
  // ∫ g dt over the accepted steps, g the integrand set on the integrator (set_integrand), by the
  // step's own quadrature (its b weights over the stage values): as accurate as the state itself,
  // where a trapezoid over the step ends is O(h²). Used for the work of the external forces.
  double integral = 0.0;
};

// Read right after each acceleration call: a scalar of the state just evaluated (e.g. the power
// of the non-conservative forces that the call computed).
using IntegrandFn = std::function<double()>;

// (t, q, v) -> vdot (nv). vdot arrives sized nv.
using AccelerationFn = std::function<void(double t, const VecX& q, const VecX& v, VecX& vdot)>;
// Called after each accepted step with the new state (commit history variables here, e.g.
// joint-resistance hysteresis: stages and rejected steps must not change history). With a
// callback, EmbeddedRungeKutta re-evaluates f after it instead of reusing the FSAL stage, and
// AdamsMoulton4 stores f evaluated after it, so forces that the commit changes are seen.
using AcceptedStepFn = std::function<void(const MbState& s)>;

struct IntegratorStats {
  long accepted = 0;    // steps taken
  long rejected = 0;    // steps redone with a smaller h
  long forced = 0;      // steps accepted at h_min although the error test failed
  long evaluations = 0; // calls of the acceleration callback
};

class Rk4Integrator {
 public:
  explicit Rk4Integrator(const Tree& tree);
  // One step of size h > 0 [s]; throws std::invalid_argument if h is not positive and finite.
  void step(const AccelerationFn& f, double h, MbState& s);
  void set_integrand(IntegrandFn g) { g_ = std::move(g); }
  const IntegratorStats& stats() const { return stats_; }

 private:
  const Tree& tree_;
  IntegrandFn g_;
  VecX dq_, dq_dot_, qi_, vi_, k_[4], l_[4];
  IntegratorStats stats_;
};

class SymplecticEuler {
 public:
  explicit SymplecticEuler(const Tree& tree);
  void step(const AccelerationFn& f, double h, MbState& s);
  const IntegratorStats& stats() const { return stats_; }

 private:
  const Tree& tree_;
  VecX a_, dq_, q_new_;
  IntegratorStats stats_;
};

struct AdaptiveOptions {
  double atol = 1e-6;     // absolute error bound per component (rad, m, rad/s, m/s), > 0
  double rtol = 1e-6;     // relative error bound, ≥ 0: |e_i| ≤ atol + rtol·max(|y_n,i|, |y_n+1,i|)
  double h_min = 1e-9;    // smallest step [s], > 0
  double h_max = 1e-3;    // largest step [s], ≥ h_min
  double h_initial = 1e-5;  // first trial step [s]
  double safety = 0.9;    // step-size safety factor, (0, 1)
  long max_steps = 10'000'000;  // attempts per advance() call before DivergenceError, > 0
  void validate() const;  // throws std::invalid_argument naming the bad option
};

// The coefficients of an explicit embedded Runge–Kutta pair whose last stage is at the new state
// (FSAL: a = b on the last row, c = 1), with the continuous extension
//   y(θ) = y_n + θ(c₁ + (1−θ)(c₂ + θ(c₃ + (1−θ)c₄))),  c₄ = Σ dᵢ·h·kᵢ
// (c₁..c₃ from the step's increment and its first and last stage rates; d = 0 is the cubic
// Hermite interpolant).
struct EmbeddedPair {
  const char* name;
  int stages;          // ≤ 7
  int embedded_order;  // order of the embedded (error-estimating) solution, for the step controller
  double c[7];
  double a[7][6];
  double b[7];         // weights of the solution kept
  double e[7];         // b − b̂
  double d[7];         // dense output's last coefficient
};
// Dormand–Prince 5(4): 7 stages (6 evaluations a step), 4th-order dense output (Hairer).
const EmbeddedPair& dormand_prince_45();
// Bogacki–Shampine 3(2): 4 stages (3 evaluations a step), cubic Hermite dense output. For runs
// whose step is capped for another reason (a coupled FE seat's dt_max), where a 5th-order step
// buys nothing.
const EmbeddedPair& bogacki_shampine_32();

// An adaptive embedded Runge–Kutta integrator on the tree's configuration manifold.
class EmbeddedRungeKutta {
 public:
  EmbeddedRungeKutta(const Tree& tree, const AdaptiveOptions& options, const EmbeddedPair& pair = dormand_prince_45());
  // Integrates from s.t to exactly t_end. Error norm: RMS over the 2·nv components of
  // e_i / (atol + rtol·max(|y_n,i|, |y_n+1,i|)), y in the chart (configuration part y_n = 0).
  // Throws sim::DivergenceError when the error is not finite at h_min or after max_steps attempts.
  void advance(const AccelerationFn& f, MbState& s, double t_end, const AcceptedStepFn& accepted = {});
  double step_size() const { return h_; }  // the next step the controller proposes [s]
  void set_integrand(IntegrandFn g) { g_ = std::move(g); }
  const IntegratorStats& stats() const { return stats_; }
  // The state at t inside the last accepted step [t_n, t_n+1] by the pair's continuous extension
  // (4th order for dopri5: Hairer, Nørsett & Wanner, §II.6; 3rd for bs3), in the chart at q_n like the stages, so that q
  // stays on the manifold; `integral` too. Valid in the accepted callback and until the next
  // step; costs no evaluation of f. At t = t_n+1 it returns the accepted state bit for bit.
  // Throws std::logic_error before the first accepted step, std::domain_error outside the step.
  void interpolate(double t, MbState& out) const;

 private:
  bool attempt(const AccelerationFn& f, MbState& s, double h, double& err);
  void keep_dense_output(const MbState& s_n, double h);
  const Tree& tree_;
  const EmbeddedPair& pair_;
  IntegrandFn g_;
  double g_stage_[7] = {}, g_fsal_ = 0.0;
  AdaptiveOptions opt_;
  double h_;
  double err_prev_ = 1e-4;     // error norm of the last accepted step (PI controller)
  bool rejected_last_ = false;  // the last attempt was rejected: the next accepted step does not grow h
  bool fsal_valid_ = false;
  VecX fsal_;  // acceleration at the current state (first-same-as-last)
  VecX K_[7], L_[7], dq_, vi_, qi_, q_new_, v_new_, eq_, ev_;
  // Dense output of the last accepted step: y(θ) = y_n + θ(c₁ + (1−θ)(c₂ + θ(c₃ + (1−θ)c₄))) for
  // y = (Δ in the chart at q_n, v, integral), θ = (t − t_n)/h.
  struct DenseStep {
    bool valid = false;
    double t_n = 0.0, h = 0.0, integral_n = 0.0;
    VecX q_n, v_n, cq[4], cv[4];
    MbState end;  // the accepted state, returned as it is at θ = 1
    double cg[4] = {};
  } dense_;
  IntegratorStats stats_;
};

struct AdamsOptions {
  double h = 1e-4;          // initial step [s]
  double h_min = 1e-4;      // set h_min = h_max = h for a fixed step (SOM-TA §4.3)
  double h_max = 1e-4;
  double atol = 1e-6;       // upper bound on |y_P − y_C| per component: atol + rtol|y|
  double rtol = 1e-6;
  double lower_ratio = 0.02;  // double h after 3 successive steps with every |y_P − y_C| below
                              // lower_ratio times the upper bound (SOM-TA's lower bound)
  long max_steps = 10'000'000;  // attempts per advance() call before DivergenceError, > 0
  void validate() const;
};

class AdamsMoulton4 {
 public:
  AdamsMoulton4(const Tree& tree, const AdamsOptions& options);
  // Integrates from s.t to t_end (the last step may overshoot by less than h if t_end is not on
  // the step grid; fixed-step runs with t_end a multiple of h land exactly).
  void advance(const AccelerationFn& f, MbState& s, double t_end, const AcceptedStepFn& accepted = {});
  double step_size() const { return h_; }
  const IntegratorStats& stats() const { return stats_; }
  void restart() { nhist_ = 0; }  // forget the history (after a discontinuity)

 private:
  void push_history(const MbState& s, const VecX& a);
  const Tree& tree_;
  AdamsOptions opt_;
  double h_;
  int nhist_ = 0;          // valid history entries (0..4), newest first
  VecX hq_[4], hv_[4], ha_[4];
  int quiet_steps_ = 0;
  Rk4Integrator rk4_;
  VecX K_[4], KP_, dqP_, dqC_, vP_, vC_, aP_, qP_, tmp_;
  IntegratorStats stats_;
};

}  // namespace sim::mb
