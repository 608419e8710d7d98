#include "sim/multibody/integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/error.h"

namespace sim::mb {

namespace {

void check_step(double h, const char* who) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument(std::string(who) + ": step h must be positive and finite");
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

// ============================================================================================
// Classical RK4 in the chart at q_n
// ============================================================================================

Rk4Integrator::Rk4Integrator(const Tree& tree) : tree_(tree) {}

void Rk4Integrator::step(const AccelerationFn& f, double h, MbState& s) {
  check_step(h, "Rk4Integrator::step");
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  const int nv = tree_.nv;
  for (int i = 0; i < 4; ++i) {
    // Stage i sits at Δ = h c_i K_{i−1}, V = v + h c_i L_{i−1} (the tableau is diagonal).
    if (i == 0) {
      dq_.setZero(nv);
      vi_ = s.v;
      qi_ = s.q;
    } else {
      dq_ = (h * c[i]) * k_[i - 1];
      vi_ = s.v + (h * c[i]) * l_[i - 1];
      tree_integrate(tree_, s.q, dq_, qi_);
    }
    l_[i].resize(nv);
    f(s.t + c[i] * h, qi_, vi_, l_[i]);
    if (g_) s.integral += h * b[i] * g_();
    tree_chart_rate(tree_, dq_, vi_, k_[i]);
  }
  dq_ = h * (b[0] * k_[0] + b[1] * k_[1] + b[2] * k_[2] + b[3] * k_[3]);
  s.v += h * (b[0] * l_[0] + b[1] * l_[1] + b[2] * l_[2] + b[3] * l_[3]);
  tree_integrate(tree_, s.q, dq_, qi_);
  s.q = qi_;
  s.t += h;
  stats_.accepted += 1;
  stats_.evaluations += 4;
}

// ============================================================================================
// Semi-implicit (symplectic) Euler
// ============================================================================================

SymplecticEuler::SymplecticEuler(const Tree& tree) : tree_(tree) {}

void SymplecticEuler::step(const AccelerationFn& f, double h, MbState& s) {
  check_step(h, "SymplecticEuler::step");
  a_.resize(tree_.nv);
  f(s.t, s.q, s.v, a_);
  s.v += h * a_;
  dq_ = h * s.v;  // chart_rate(0, v) = v for every joint
  tree_integrate(tree_, s.q, dq_, q_new_);
  s.q = q_new_;
  s.t += h;
  stats_.accepted += 1;
  stats_.evaluations += 1;
}

// ============================================================================================
// Embedded Runge-Kutta pairs: Dormand-Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett &
// Wanner, Solving ODE I, §II.5) and Bogacki-Shampine 3(2) (Bogacki & Shampine 1989)
// ============================================================================================

const EmbeddedPair& dormand_prince_45() {
  static const EmbeddedPair pair{
      "dopri5",
      7,
      4,
      {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0},
      {{},
       {1.0 / 5},
       {3.0 / 40, 9.0 / 40},
       {44.0 / 45, -56.0 / 15, 32.0 / 9},
       {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
       {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
       {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}},
      {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0.0},
      // b − b̂ (5th-order minus embedded 4th-order weights).
      {71.0 / 57600, 0.0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40},
      // Hairer's DOPRI5 continuous extension, order 4.
      {-12715105075.0 / 11282082432.0, 0.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0,
       701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0}};
  return pair;
}

const EmbeddedPair& bogacki_shampine_32() {
  static const EmbeddedPair pair{
      "bs3",
      4,
      2,
      {0.0, 1.0 / 2, 3.0 / 4, 1.0},
      {{}, {1.0 / 2}, {0.0, 3.0 / 4}, {2.0 / 9, 1.0 / 3, 4.0 / 9}},
      {2.0 / 9, 1.0 / 3, 4.0 / 9, 0.0},
      // b − b̂, b̂ = (7/24, 1/4, 1/3, 1/8).
      {2.0 / 9 - 7.0 / 24, 1.0 / 3 - 1.0 / 4, 4.0 / 9 - 1.0 / 3, -1.0 / 8},
      // d = 0: the cubic Hermite interpolant of the step's ends and end rates, order 3.
      {}};
  return pair;
}

namespace {

// y(θ) − y_n of the continuous extension from its four coefficients.
template <class T>
T dense_increment(double theta, const T& c1, const T& c2, const T& c3, const T& c4) {
  const double u = 1.0 - theta;
  return theta * (c1 + u * (c2 + theta * (c3 + u * c4)));
}

// The four coefficients of one component group from its increment y_n+1 − y_n, the first and last
// stage rates and the stage rates k_i (each already times h).
template <class T, class Stage>
void dense_coefficients(const EmbeddedPair& p, const T& increment, const Stage& hk, T c[4]) {
  c[0] = increment;
  c[1] = hk(0) - increment;
  c[2] = increment - hk(p.stages - 1) - c[1];
  c[3] = p.d[0] * hk(0);
  for (int i = 1; i < p.stages; ++i)
    if (p.d[i] != 0.0) c[3] = c[3] + p.d[i] * hk(i);
}
}  // namespace

void AdaptiveOptions::validate() const {
  require(atol > 0 && std::isfinite(atol), "AdaptiveOptions.atol must be > 0");
  require(rtol >= 0 && std::isfinite(rtol), "AdaptiveOptions.rtol must be >= 0");
  require(h_min > 0 && std::isfinite(h_min), "AdaptiveOptions.h_min must be > 0");
  require(h_max >= h_min && std::isfinite(h_max), "AdaptiveOptions.h_max must be >= h_min");
  require(h_initial > 0 && std::isfinite(h_initial), "AdaptiveOptions.h_initial must be > 0");
  require(safety > 0 && safety < 1, "AdaptiveOptions.safety must be in (0, 1)");
  require(max_steps > 0, "AdaptiveOptions.max_steps must be > 0");
}

EmbeddedRungeKutta::EmbeddedRungeKutta(const Tree& tree, const AdaptiveOptions& options, const EmbeddedPair& pair)
    : tree_(tree), pair_(pair), opt_(options), h_(std::clamp(options.h_initial, options.h_min, options.h_max)) {
  opt_.validate();
}

// One trial step of size h from s; on return (q_new_, v_new_) hold the higher-order solution and
// err the scaled error norm. The last stage's acceleration is f at the new state (FSAL).
bool EmbeddedRungeKutta::attempt(const AccelerationFn& f, MbState& s, double h, double& err) {
  const int nv = tree_.nv;
  const EmbeddedPair& p = pair_;
  for (int i = 0; i < p.stages; ++i) {
    dq_.setZero(nv);
    vi_ = s.v;
    for (int j = 0; j < i; ++j) {
      if (p.a[i][j] == 0.0) continue;
      dq_ += (h * p.a[i][j]) * K_[j];
      vi_ += (h * p.a[i][j]) * L_[j];
    }
    L_[i].resize(nv);
    if (i == 0) {
      qi_ = s.q;
      if (fsal_valid_) {
        L_[0] = fsal_;
        g_stage_[0] = g_fsal_;
      } else {
        f(s.t, s.q, s.v, L_[0]);
        ++stats_.evaluations;
        if (g_) g_stage_[0] = g_();
      }
    } else {
      tree_integrate(tree_, s.q, dq_, qi_);
      f(s.t + p.c[i] * h, qi_, vi_, L_[i]);
      ++stats_.evaluations;
      if (g_) g_stage_[i] = g_();
    }
    tree_chart_rate(tree_, dq_, vi_, K_[i]);
    if (i == p.stages - 1) { q_new_ = qi_; v_new_ = vi_; }  // the last stage is the solution
  }
  eq_.setZero(nv);
  ev_.setZero(nv);
  for (int i = 0; i < p.stages; ++i) {
    eq_ += (h * p.e[i]) * K_[i];
    ev_ += (h * p.e[i]) * L_[i];
  }
  // Δ of the new state in the chart (y_n = 0 there) for the relative part of the bound.
  dq_.setZero(nv);
  for (int i = 0; i < p.stages; ++i) dq_ += (h * p.b[i]) * K_[i];
  double sum = 0.0;
  for (int k = 0; k < nv; ++k) {
    const double sq = opt_.atol + opt_.rtol * std::abs(dq_[k]);
    const double sv = opt_.atol + opt_.rtol * std::max(std::abs(s.v[k]), std::abs(v_new_[k]));
    sum += (eq_[k] / sq) * (eq_[k] / sq) + (ev_[k] / sv) * (ev_[k] / sv);
  }
  err = nv > 0 ? std::sqrt(sum / (2.0 * nv)) : 0.0;
  return std::isfinite(err) && err <= 1.0;
}

void EmbeddedRungeKutta::advance(const AccelerationFn& f, MbState& s, double t_end, const AcceptedStepFn& accepted) {
  if (!(t_end >= s.t)) throw std::invalid_argument("EmbeddedRungeKutta::advance: t_end is before the current time");
  // Relative time tolerance for "arrived": 1e-12 of the time scale absorbs summation round-off.
  const double t_eps = 1e-12 * std::max(1.0, std::abs(t_end));
  long attempts = 0;
  while (t_end - s.t > t_eps) {
    if (++attempts > opt_.max_steps)
      throw DivergenceError(s.t, "", "EmbeddedRungeKutta::advance: step attempts", static_cast<double>(attempts));
    // Reach t_end in one step when it is at most 10 % beyond the step the controller asks for
    // (and within h_max, to round-off), rather than with a sliver of a step after it; the error
    // estimate still judges that step. Landing exactly keeps a caller's time grid free of drift.
    const bool last = t_end - s.t <= std::min(1.1 * h_, opt_.h_max) + t_eps;
    const double h = last ? t_end - s.t : h_;
    double err = 0.0;
    const bool ok = attempt(f, s, h, err);
    // PI controller (Hairer, Nørsett & Wanner §II.4, as their DOPRI5): h_new = h·safety·err^(−α)·
    // err_prev^β with α = 1/(p̂ + 1) − 0.75β (p̂ the embedded order: 0.2 for dopri5), β = 0.04,
    // clamped to [0.2, 5]; no growth right after a rejection. The β term damps the accept/reject
    // cycles of a plain err^(−1/(p̂+1)) rule.
    constexpr double kBeta = 0.04;
    const double kAlpha = 1.0 / (pair_.embedded_order + 1) - 0.75 * kBeta;
    const double fac = std::isfinite(err) && err > 0
                           ? opt_.safety * std::pow(err, -kAlpha) * std::pow(err_prev_, kBeta)
                           : 5.0;
    if (ok || h <= opt_.h_min * (1 + 1e-12)) {
      if (!std::isfinite(err))
        throw DivergenceError(s.t, "", "EmbeddedRungeKutta::advance: error estimate at h_min", err);
      if (!ok) ++stats_.forced;
      ++stats_.accepted;
      dense_.q_n = s.q;
      dense_.v_n = s.v;
      dense_.t_n = s.t;
      dense_.integral_n = s.integral;
      s.q = q_new_;
      s.v = v_new_;
      s.t = last ? t_end : s.t + h;
      if (g_)
        for (int i = 0; i < pair_.stages; ++i) s.integral += h * pair_.b[i] * g_stage_[i];
      fsal_ = L_[pair_.stages - 1];
      g_fsal_ = g_stage_[pair_.stages - 1];
      keep_dense_output(s, h);
      fsal_valid_ = true;
      if (accepted) {
        accepted(s);
        fsal_valid_ = false;  // the commit may change the forces at this very state (a tone lost)
      }
      const double grow = rejected_last_ ? 1.0 : 5.0;
      if (!last || fac < 1.0) h_ = std::clamp(h * std::clamp(fac, 0.2, grow), opt_.h_min, opt_.h_max);
      err_prev_ = std::max(err, 1e-4);
      rejected_last_ = false;
    } else {
      ++stats_.rejected;
      h_ = std::clamp(h * std::clamp(fac, 0.2, 1.0), opt_.h_min, opt_.h_max);
      rejected_last_ = true;
    }
  }
  // The callback may change the model inputs between advance() calls (a new pulse segment...):
  // do not carry the FSAL acceleration across calls.
  fsal_valid_ = false;
}

// The continuous extension's coefficients of the step just accepted (from the state before it,
// kept in dense_, to s after it).
void EmbeddedRungeKutta::keep_dense_output(const MbState& s, double h) {
  dense_.h = h;
  dense_coefficients<VecX>(pair_, dq_, [&](int i) -> VecX { return h * K_[i]; }, dense_.cq);
  dense_coefficients<VecX>(pair_, s.v - dense_.v_n, [&](int i) -> VecX { return h * L_[i]; }, dense_.cv);
  dense_coefficients<double>(pair_, s.integral - dense_.integral_n, [&](int i) { return h * g_stage_[i]; }, dense_.cg);
  dense_.end = s;
  dense_.valid = true;
}

void EmbeddedRungeKutta::interpolate(double t, MbState& out) const {
  if (!dense_.valid) throw std::logic_error("EmbeddedRungeKutta::interpolate: no accepted step yet");
  const double theta = (t - dense_.t_n) / dense_.h;
  // 1e-9 of a step: a sample time computed as k·Δt may miss the step end by round-off.
  if (!(theta >= -1e-9 && theta <= 1.0 + 1e-9))
    throw std::domain_error("EmbeddedRungeKutta::interpolate: t is outside the last step");
  if (theta >= 1.0) {
    out = dense_.end;
    return;
  }
  const double th = std::max(theta, 0.0);
  const VecX dq = dense_increment<VecX>(th, dense_.cq[0], dense_.cq[1], dense_.cq[2], dense_.cq[3]);
  tree_integrate(tree_, dense_.q_n, dq, out.q);
  out.v = dense_.v_n + dense_increment<VecX>(th, dense_.cv[0], dense_.cv[1], dense_.cv[2], dense_.cv[3]);
  out.integral = dense_.integral_n + dense_increment<double>(th, dense_.cg[0], dense_.cg[1], dense_.cg[2], dense_.cg[3]);
  out.t = th == 0.0 ? dense_.t_n : t;
}

// ============================================================================================
// Adams-Bashforth-Moulton 4 (SOM-TA eqs. 100-101), history in the chart at q_n
// ============================================================================================

void AdamsOptions::validate() const {
  require(h > 0 && std::isfinite(h), "AdamsOptions.h must be > 0");
  require(h_min > 0 && h_min <= h, "AdamsOptions.h_min must be > 0 and <= h");
  require(h_max >= h && std::isfinite(h_max), "AdamsOptions.h_max must be >= h");
  require(atol > 0, "AdamsOptions.atol must be > 0");
  require(rtol >= 0, "AdamsOptions.rtol must be >= 0");
  require(lower_ratio > 0 && lower_ratio < 1, "AdamsOptions.lower_ratio must be in (0, 1)");
  require(max_steps > 0, "AdamsOptions.max_steps must be > 0");
}

AdamsMoulton4::AdamsMoulton4(const Tree& tree, const AdamsOptions& options)
    : tree_(tree), opt_(options), h_(options.h), rk4_(tree) {
  opt_.validate();
}

void AdamsMoulton4::push_history(const MbState& s, const VecX& a) {
  for (int j = 3; j > 0; --j) { hq_[j] = hq_[j - 1]; hv_[j] = hv_[j - 1]; ha_[j] = ha_[j - 1]; }
  hq_[0] = s.q; hv_[0] = s.v; ha_[0] = a;
  nhist_ = std::min(nhist_ + 1, 4);
}

void AdamsMoulton4::advance(const AccelerationFn& f, MbState& s, double t_end, const AcceptedStepFn& accepted) {
  if (!(t_end >= s.t)) throw std::invalid_argument("AdamsMoulton4::advance: t_end is before the current time");
  const int nv = tree_.nv;
  const double t_eps = 1e-9 * h_;
  tmp_.resize(nv);
  long attempts = 0;
  while (t_end - s.t > t_eps) {
    if (++attempts > opt_.max_steps)
      throw DivergenceError(s.t, "", "AdamsMoulton4::advance: step attempts", static_cast<double>(attempts));
    if (nhist_ == 0) {
      f(s.t, s.q, s.v, tmp_);
      ++stats_.evaluations;
      push_history(s, tmp_);
      quiet_steps_ = 0;
    }
    if (nhist_ < 4) {  // RK4 starter (SOM-TA §4.3)
      rk4_.step(f, h_, s);
      if (accepted) accepted(s);  // commit history first: the stored f must see it
      f(s.t, s.q, s.v, tmp_);
      stats_.evaluations += 5;
      ++stats_.accepted;
      push_history(s, tmp_);
      continue;
    }
    // Past states in the chart at q_n: Δ_j = q_n ⊖ q_{n−j}, K_j = chart_rate(Δ_j, v_{n−j}).
    for (int j = 0; j < 4; ++j) {
      tree_difference(tree_, hq_[0], hq_[j], dqP_);
      tree_chart_rate(tree_, dqP_, hv_[j], K_[j]);
    }
    const double h24 = h_ / 24.0;
    dqP_ = h24 * (55 * K_[0] - 59 * K_[1] + 37 * K_[2] - 9 * K_[3]);        // eq. 100
    vP_ = hv_[0] + h24 * (55 * ha_[0] - 59 * ha_[1] + 37 * ha_[2] - 9 * ha_[3]);
    tree_integrate(tree_, hq_[0], dqP_, qP_);
    aP_.resize(nv);
    f(s.t + h_, qP_, vP_, aP_);
    tree_chart_rate(tree_, dqP_, vP_, KP_);
    dqC_ = h24 * (9 * KP_ + 19 * K_[0] - 5 * K_[1] + K_[2]);                  // eq. 101
    vC_ = hv_[0] + h24 * (9 * aP_ + 19 * ha_[0] - 5 * ha_[1] + ha_[2]);
    ++stats_.evaluations;
    // Predictor-corrector difference against the mixed bound, per component.
    double err = 0.0;
    for (int k = 0; k < nv; ++k) {
      const double sq = opt_.atol + opt_.rtol * std::abs(dqC_[k]);
      const double sv = opt_.atol + opt_.rtol * std::abs(vC_[k]);
      err = std::max({err, std::abs(dqC_[k] - dqP_[k]) / sq, std::abs(vC_[k] - vP_[k]) / sv});
    }
    if (!(err <= 1.0) && h_ > opt_.h_min * (1 + 1e-12)) {
      // Halve h. SOM-TA interpolated past data; seatsim restarts with RK4 from q_n instead.
      ++stats_.rejected;
      h_ = std::max(0.5 * h_, opt_.h_min);
      s.q = hq_[0]; s.v = hv_[0];
      restart();
      continue;
    }
    if (!std::isfinite(err)) throw DivergenceError(s.t, "", "AdamsMoulton4::advance: predictor-corrector difference", err);
    if (!(err <= 1.0)) ++stats_.forced;
    tree_integrate(tree_, hq_[0], dqC_, s.q);
    s.v = vC_;
    s.t += h_;
    if (accepted) accepted(s);
    f(s.t, s.q, s.v, tmp_);  // the final E of PECE
    ++stats_.evaluations;
    ++stats_.accepted;
    push_history(s, tmp_);
    quiet_steps_ = err < opt_.lower_ratio ? quiet_steps_ + 1 : 0;
    if (quiet_steps_ >= 3 && 2 * h_ <= opt_.h_max * (1 + 1e-12)) {
      h_ *= 2;  // SOM-TA selected alternate past data; seatsim restarts with RK4
      restart();
    }
  }
}

}  // namespace sim::mb
