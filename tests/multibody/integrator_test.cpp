// Tests sim/multibody/integrator.cpp: convergence order, conservation, manifold integration.
#include "sim/multibody/integrator.h"

#include "sim/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "sim/multibody/aba.h"
#include "sim/multibody/energy.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/rotation.h"
#include "sim/multibody/sample_trees.h"

namespace sim::mb {
namespace {

// ---- harmonic oscillator: a slider mass m on a spring k, x(t) = x0 cos(ωt) ----
struct Oscillator {
  Tree tree;
  double m = 2.0, k = 50.0, x0 = 0.1;
  Oscillator() {
    tree.gravity_W.setZero();
    tree.add_body("mass", -1, JointSlider(Vec3::UnitX()), Transform(), SpatialInertia::from_mass_centre(m, Vec3::Zero(), Mat3::Identity() * 0.01));
  }
  double omega() const { return std::sqrt(k / m); }
  AccelerationFn accel() const {
    return [this](double, const VecX& q, const VecX&, VecX& a) { a[0] = -k * q[0] / m; };
  }
  MbState start() const {
    MbState s;
    s.q = VecX::Constant(1, x0);
    s.v = VecX::Zero(1);
    return s;
  }
  double error(const MbState& s) const { return std::abs(s.q[0] - x0 * std::cos(omega() * s.t)); }
};

template <class Integrator>
double oscillator_error(double h, double t_end) {
  Oscillator o;
  Integrator integ(o.tree);
  MbState s = o.start();
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int i = 0; i < n; ++i) integ.step(o.accel(), h, s);
  return o.error(s);
}

// RK4's global error ~h⁴: halving h divides it by 2⁴ = 16. ωh = 0.05..0.0125 is in the asymptotic
// range (next term ~(ωh)² ≈ 0.3 % of the ratio), so the ratio must lie in [15, 17].
TEST(Rk4, FourthOrderOnHarmonicOscillator) {
  const double e1 = oscillator_error<Rk4Integrator>(0.01, 1.0);
  const double e2 = oscillator_error<Rk4Integrator>(0.005, 1.0);
  const double e3 = oscillator_error<Rk4Integrator>(0.0025, 1.0);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.0);
}

// Symplectic Euler is first order: ratio 2 (±0.2 for the O(h) correction at ωh ≤ 0.05).
TEST(SymplecticEulerTest, FirstOrderOnHarmonicOscillator) {
  const double e1 = oscillator_error<SymplecticEuler>(0.01, 1.0);
  const double e2 = oscillator_error<SymplecticEuler>(0.005, 1.0);
  EXPECT_NEAR(e1 / e2, 2.0, 0.2);
}

// SOM-TA's Adams-Moulton PC is 4th order at a fixed step (h_min = h_max = h).
TEST(AdamsMoulton, FourthOrderAtFixedStep) {
  auto run = [](double h) {
    Oscillator o;
    AdamsOptions opt;
    opt.h = opt.h_min = opt.h_max = h;
    opt.atol = 1e9;  // bounds never hit: fixed step (SOM-TA §4.3: make the bounds prohibitive)
    AdamsMoulton4 abm(o.tree, opt);
    MbState s = o.start();
    abm.advance(o.accel(), s, 1.0);
    EXPECT_NEAR(s.t, 1.0, 1e-9);
    return o.error(s);
  };
  const double e1 = run(0.01), e2 = run(0.005);
  EXPECT_NEAR(e1 / e2, 16.0, 1.5);  // PC pair: the leading term dominates only to ~5 % at ωh = 0.05
}

// The variable-step Adams-Moulton keeps |x − exact| near its bound and doubles/halves h.
TEST(AdamsMoulton, VariableStepMeetsBound) {
  Oscillator o;
  AdamsOptions opt;
  opt.h = 1e-3;
  opt.h_min = 1e-6;
  opt.h_max = 0.1;
  opt.atol = 1e-9;
  opt.rtol = 0.0;
  AdamsMoulton4 abm(o.tree, opt);
  MbState s = o.start();
  abm.advance(o.accel(), s, 2.0);
  // Global error: ~300 steps each with local error below 1e-9·(19/270) (Milne); allow 1e-6.
  EXPECT_LT(o.error(s), 1e-6);
  EXPECT_GT(abm.stats().accepted, 10);
}

// Dormand-Prince meets a tight tolerance and lands on t_end.
TEST(DormandPrince, MeetsToleranceOnOscillator) {
  Oscillator o;
  AdaptiveOptions opt;
  opt.atol = 1e-10;
  opt.rtol = 1e-10;
  opt.h_max = 0.1;
  EmbeddedRungeKutta dp(o.tree, opt);
  MbState s = o.start();
  dp.advance(o.accel(), s, 3.0);
  EXPECT_DOUBLE_EQ(s.t, 3.0);
  // Global error after ~100 steps of local error ≤ 1e-10: allow 1e-8.
  EXPECT_LT(o.error(s), 1e-8);
  EXPECT_EQ(dp.stats().forced, 0);
  AdaptiveOptions bad;
  bad.h_max = 0.0;
  EXPECT_THROW(EmbeddedRungeKutta(o.tree, bad), std::invalid_argument);
  // A blow-up ends the run with a DivergenceError instead of grinding at h_min.
  AdaptiveOptions few = opt;
  few.max_steps = 5;
  EmbeddedRungeKutta short_dp(o.tree, few);
  MbState s2 = o.start();
  EXPECT_THROW(short_dp.advance(o.accel(), s2, 3.0), DivergenceError);
  const AccelerationFn nan_accel = [](double, const VecX&, const VecX&, VecX& a) { a[0] = std::nan(""); };
  AdaptiveOptions tiny = opt;
  tiny.h_min = tiny.h_initial = 1e-3;
  EmbeddedRungeKutta nan_dp(o.tree, tiny);
  MbState s3 = o.start();
  EXPECT_THROW(nan_dp.advance(nan_accel, s3, 1.0), DivergenceError);
}

// Advanced onto a grid k·Δt with h_max = Δt (how a run lands its steps on the channel samples),
// each advance() ends exactly on its grid time, not a round-off short of it (a time left at
// 0.29999999999999849 instead of 0.3 once made a report differ from its rebuild), and takes one
// step per grid interval where the controller would step at h_max: the 10 % stretch takes a last
// step slightly longer than asked for instead of adding a sliver step.
TEST(DormandPrince, LandsExactlyOnAGridOfItsMaximumStep) {
  Oscillator o;
  AdaptiveOptions opt;
  opt.atol = 1e-4;
  opt.rtol = 1e-4;
  const double dt = 1e-3;
  opt.h_max = opt.h_initial = dt;
  for (const EmbeddedPair& pair : {dormand_prince_45(), bogacki_shampine_32()}) {
    EmbeddedRungeKutta integ(o.tree, opt, pair);
    MbState s = o.start();
    const long n = 3000;
    for (long k = 1; k <= n; ++k) {
      integ.advance(o.accel(), s, static_cast<double>(k) * dt);
      ASSERT_EQ(s.t, static_cast<double>(k) * dt) << "grid time " << k;
    }
    EXPECT_EQ(integ.stats().accepted, n);
    EXPECT_EQ(integ.stats().rejected, 0);
  }
}

// The integrand quadrature (MbState::integral): the spring's power on the mass, P = −k x v, has
// the exact integral W(t) = (k/2)·x0²·sin²(ωt). RK4 integrates it with its own weights: 4th order
// (halving h divides the error by 16, within [14, 18] at ωh ≤ 0.05), where a trapezoid over the
// step ends would be 2nd order; dopri5 at 1e-10 meets 1e-8 of k x0²/2 like the state.
TEST(Quadrature, IntegrandIsIntegratedAtTheIntegratorsOrder) {
  Oscillator o;
  double x = 0.0, v = 0.0;  // the state of the last acceleration call
  const AccelerationFn f = [&](double t, const VecX& q, const VecX& qd, VecX& a) {
    o.accel()(t, q, qd, a);
    x = q[0];
    v = qd[0];
  };
  const IntegrandFn power = [&] { return -o.k * x * v; };
  const double T = 3.0, scale = 0.5 * o.k * o.x0 * o.x0;
  const auto exact = [&](double t) { return scale * std::pow(std::sin(o.omega() * t), 2); };
  const auto rk4_error = [&](double h) {
    Rk4Integrator rk(o.tree);
    rk.set_integrand(power);
    MbState s = o.start();
    const int n = static_cast<int>(std::lround(T / h));
    for (int i = 0; i < n; ++i) rk.step(f, h, s);
    return std::abs(s.integral - exact(s.t));
  };
  const double h = 0.01;  // ωh = 0.05
  const double ratio = rk4_error(h) / rk4_error(h / 2);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
  AdaptiveOptions opt;
  opt.atol = opt.rtol = 1e-10;
  opt.h_max = 0.1;
  EmbeddedRungeKutta dp(o.tree, opt);
  dp.set_integrand(power);
  MbState s = o.start();
  dp.advance(f, s, T, [](const MbState&) {});
  EXPECT_LT(std::abs(s.integral - exact(T)), 1e-8 * scale);
}

// Largest error of the dense output at the middle of each step, in x and in the spring's work,
// over 2 s of fixed steps h (h_min = h_max = h, so every step is accepted).
struct DenseErrors {
  double x = 0.0, work = 0.0;
  double x_at_steps = 0.0;  // largest error at the step ends
};
DenseErrors dense_output_errors(double h, const EmbeddedPair& pair = dormand_prince_45()) {
  Oscillator o;
  double x = 0.0, v = 0.0;
  const AccelerationFn f = [&](double t, const VecX& q, const VecX& qd, VecX& a) {
    o.accel()(t, q, qd, a);
    x = q[0];
    v = qd[0];
  };
  AdaptiveOptions opt;
  opt.h_min = opt.h_max = opt.h_initial = h;
  EmbeddedRungeKutta dp(o.tree, opt, pair);
  dp.set_integrand([&] { return -o.k * x * v; });
  MbState s = o.start(), mid;
  DenseErrors e;
  double t_prev = 0.0;
  dp.advance(f, s, 2.0, [&](const MbState& st) {
    dp.interpolate(0.5 * (t_prev + st.t), mid);
    e.x = std::max(e.x, o.error(mid));
    const double work = 0.5 * o.k * o.x0 * o.x0 * std::pow(std::sin(o.omega() * mid.t), 2);
    e.work = std::max(e.work, std::abs(mid.integral - work));
    e.x_at_steps = std::max(e.x_at_steps, o.error(st));
    t_prev = st.t;
  });
  return e;
}

// The continuous extension is of order 4 (local error ~h⁵): halving the step divides the
// mid-step error by ≈ 2⁵ = 32 (ωh = 0.05 .. 0.025; the step's own global error is also O(h⁵)).
// A cubic Hermite or a linear interpolant between the step ends would give 16 or 4. The work
// integral interpolates with the same weights and order. At θ = 1 it returns the accepted state
// bit for bit, and before the first step or outside the step it refuses.
TEST(DormandPrince, DenseOutputIsFourthOrderInsideTheStep) {
  const DenseErrors e1 = dense_output_errors(0.01), e2 = dense_output_errors(0.005);
  EXPECT_GT(e1.x / e2.x, 26.0) << e1.x << " " << e2.x;
  EXPECT_LT(e1.x / e2.x, 38.0);
  EXPECT_GT(e1.work / e2.work, 26.0) << e1.work << " " << e2.work;
  EXPECT_LT(e1.work / e2.work, 38.0);
  EXPECT_LT(e1.x, 1e-7);  // (ωh)⁵·x0 ≈ 3e-8 m at ωh = 0.05: the size of one step's error

  Oscillator o;
  AdaptiveOptions opt;
  EmbeddedRungeKutta dp(o.tree, opt);
  MbState s = o.start(), at_end;
  EXPECT_THROW(dp.interpolate(0.0, at_end), std::logic_error);
  bool checked = false;
  dp.advance(o.accel(), s, 0.3, [&](const MbState& st) {
    if (checked) return;
    dp.interpolate(st.t, at_end);
    EXPECT_EQ(std::memcmp(at_end.q.data(), st.q.data(), sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(at_end.v.data(), st.v.data(), sizeof(double)), 0);
    EXPECT_EQ(at_end.t, st.t);
    EXPECT_THROW(dp.interpolate(st.t + 0.01, at_end), std::domain_error);
    checked = true;
  });
  EXPECT_TRUE(checked);
}

// Bogacki–Shampine 3(2) at fixed steps: global error ~h³, so halving h divides the error at the
// step ends by 2³ = 8 (ωh = 0.05 .. 0.025: the next term shifts the ratio by ~(ωh)², hence
// [7, 9]; dopri5 would give 32, RK2 4). Its cubic Hermite dense output adds an O(h⁴) error to the
// O(h³) one it interpolates: the mid-step error keeps the order (ratio > 7) and stays within 1.5×
// the error at the step ends (measured: equal to 0.05 %; a linear interpolant would add
// (ωh)²/8·x0 ≈ 3e-5 m, 6× the 5e-6 m at the step ends).
// Three evaluations a step: the last stage is the next step's first (FSAL).
TEST(BogackiShampine, ThirdOrderWithItsDenseOutput) {
  const DenseErrors e1 = dense_output_errors(0.01, bogacki_shampine_32());
  const DenseErrors e2 = dense_output_errors(0.005, bogacki_shampine_32());
  EXPECT_GT(e1.x_at_steps / e2.x_at_steps, 7.0) << e1.x_at_steps << " " << e2.x_at_steps;
  EXPECT_LT(e1.x_at_steps / e2.x_at_steps, 9.0);
  EXPECT_GT(e1.x / e2.x, 7.0) << e1.x << " " << e2.x;
  EXPECT_LT(e1.x, 1.5 * e1.x_at_steps);
  EXPECT_GT(e1.work / e2.work, 7.0) << e1.work << " " << e2.work;

  Oscillator o;
  AdaptiveOptions opt;
  opt.atol = opt.rtol = 1e-9;
  opt.h_max = 0.1;
  EmbeddedRungeKutta bs(o.tree, opt, bogacki_shampine_32());
  MbState s = o.start();
  bs.advance(o.accel(), s, 3.0);
  EXPECT_DOUBLE_EQ(s.t, 3.0);
  EXPECT_LT(o.error(s), 1e-7);  // measured 1.0e-8 after 2,657 steps of local error ≤ 1e-9
  EXPECT_EQ(bs.stats().forced, 0);
  const long attempts = bs.stats().accepted + bs.stats().rejected;
  EXPECT_LE(bs.stats().evaluations, 3 * attempts + 1);
}

// On SO(3) the dense output lives in the chart at q_n: quaternions stay unit, and a tumbling body
// interpolated at mid-step agrees with a fine reference to the step's accuracy.
TEST(DormandPrince, DenseOutputStaysOnTheRotationManifold) {
  Tree t;
  t.gravity_W.setZero();
  t.add_body("body", -1, JointBall{}, Transform(), SpatialInertia::from_mass_centre(1.0, Vec3::Zero(), Vec3(0.1, 0.2, 0.25).asDiagonal()));
  TreeData d(t);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(t, q, v, VecX::Zero(3), {}, d); };
  AdaptiveOptions coarse;
  coarse.h_min = coarse.h_max = coarse.h_initial = 0.01;
  EmbeddedRungeKutta dp(t, coarse);
  MbState s{0.0, tree_neutral(t), Vec3(0.1, 8.0, 0.5)}, mid;
  std::vector<MbState> mids;
  double t_prev = 0.0;
  dp.advance(f, s, 0.5, [&](const MbState& st) {
    dp.interpolate(0.5 * (t_prev + st.t), mid);
    mids.push_back(mid);
    t_prev = st.t;
  });
  ASSERT_EQ(mids.size(), 50u);
  double worst = 0.0, norm_error = 0.0;
  AdaptiveOptions fine;
  fine.atol = fine.rtol = 1e-12;
  EmbeddedRungeKutta ref_dp(t, fine);
  MbState ref{0.0, tree_neutral(t), Vec3(0.1, 8.0, 0.5)};
  for (const MbState& m : mids) {
    ref_dp.advance(f, ref, m.t);
    VecX dq;
    tree_difference(t, ref.q, m.q, dq);
    worst = std::max(worst, dq.norm());
    norm_error = std::max(norm_error, std::abs(m.q.norm() - 1.0));
  }
  // |ω|h = 0.08 rad: a step's error is ~(|ω|h)⁵ ≈ 3e-6 rad, times the steps so far: 1e-5.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(norm_error, 1e-14);  // a unit quaternion by construction (exp of the chart increment)
}

// ---- rigid body rotation on SO(3) ----

// RK4 in the exponential chart keeps 4th order on a tumbling asymmetric body (torque-free, the
// intermediate axis is unstable, so the motion is far from a fixed-axis rotation). Reference: RK4
// at h/16. Ratio within [14, 18]: a chart-rate error (missing Jr⁻¹) would make it ~4 or less.
TEST(Rk4, FourthOrderOnTumblingBody) {
  Tree t;
  t.gravity_W.setZero();
  t.add_body("body", -1, JointBall{}, Transform(), SpatialInertia::from_mass_centre(1.0, Vec3::Zero(), Vec3(0.1, 0.2, 0.25).asDiagonal()));
  TreeData d(t);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(t, q, v, VecX::Zero(3), {}, d); };
  auto run = [&](double h) {
    MbState s{0.0, tree_neutral(t), Vec3(0.1, 8.0, 0.5)};
    Rk4Integrator rk(t);
    const int n = static_cast<int>(std::lround(1.0 / h));
    for (int i = 0; i < n; ++i) rk.step(f, h, s);
    return s;
  };
  const MbState ref = run(1e-3 / 16);
  auto err = [&](const MbState& s) {
    VecX dq;
    tree_difference(t, ref.q, s.q, dq);
    return dq.norm();
  };
  const double e1 = err(run(4e-3)), e2 = err(run(2e-3));
  EXPECT_NEAR(e1 / e2, 16.0, 2.0) << e1 << " " << e2;
  EXPECT_LT(e2, 1e-5);
}

// A free body spinning about y passes 90° pitch (the Euler-angle singularity of SOM-TA eq. 6)
// without noticing: the orientation matches Ry(ωt) to round-off-level RK4 error, and the
// quaternion stays unit.
TEST(Manifold, PassesNinetyDegreesPitch) {
  Tree t;
  t.gravity_W.setZero();
  t.add_body("body", -1, JointFree{}, Transform(), SpatialInertia::from_mass_centre(2.0, Vec3::Zero(), Vec3(0.1, 0.2, 0.25).asDiagonal()));
  TreeData d(t);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(t, q, v, VecX::Zero(6), {}, d); };
  const double w = 3.0;
  VecX v0(6);
  v0 << 0, w, 0, 0.5, 0, 0;
  MbState s{0.0, tree_neutral(t), v0};
  Rk4Integrator rk(t);
  double max_err = 0.0, max_pitch = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 1 s: pitch runs 0 → 3 rad through π/2
    rk.step(f, 1e-3, s);
    forward_kinematics(t, s.q, s.v, d);
    max_err = std::max(max_err, (d.X_WB[0].R() - rot_y(w * s.t)).norm());
    max_pitch = std::max(max_pitch, euler_zyx(d.X_WB[0].R()).pitch);
    EXPECT_NEAR(s.q.segment<4>(3).norm(), 1.0, 1e-14);
  }
  // Rotation about a principal axis at constant rate: the body velocity is constant, so every RK
  // stage is exact up to round-off; 1e-12 over 1000 steps.
  EXPECT_LT(max_err, 1e-12);
  EXPECT_NEAR(max_pitch, kPi / 2, w * 1e-3);  // it did get to 90° (sampled every ω·h rad)
  // The mass centre (the body origin) keeps its initial world velocity (0.5, 0, 0) m/s.
  const Vec3 p_exact(0.5 * s.t, 0.0, 0.0);
  EXPECT_LT((s.q.head<3>() - p_exact).norm(), 1e-10);
}

// ---- conservation in free flight ----

// Hybrid III sample tree flying free, no gravity, no dissipation, large random joint rates:
// kinetic energy and spatial momentum are invariants. Dormand-Prince at atol = rtol = 1e-10:
// relative energy drift < 1e-6 over 0.3 s (the brief's bound; observed 3e-13), momentum drift
// < 1e-8 of its size (observed 2e-11: each step conserves momentum to the local error).
TEST(FreeFlight, ConservesEnergyAndMomentum) {
  Tree t = sample_hybrid3_tree();
  t.gravity_W.setZero();
  TreeData d(t);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  MbState s{0.0, tree_neutral(t), VecX(t.nv)};
  for (int i = 0; i < t.nv; ++i) s.v[i] = 3.0 * u(rng);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(t, q, v, VecX::Zero(t.nv), {}, d); };
  forward_kinematics(t, s.q, s.v, d);
  const double T0 = kinetic_energy(t, d);
  const Force h0 = spatial_momentum_W(t, d);
  AdaptiveOptions opt;
  opt.atol = opt.rtol = 1e-10;
  EmbeddedRungeKutta dp(t, opt);
  dp.advance(f, s, 0.3);
  forward_kinematics(t, s.q, s.v, d);
  EXPECT_LT(std::abs(kinetic_energy(t, d) - T0) / T0, 1e-6);
  const Force h1 = spatial_momentum_W(t, d);
  EXPECT_LT((h1.lin() - h0.lin()).norm(), 1e-8 * h0.lin().norm());
  EXPECT_LT((h1.ang() - h0.ang()).norm(), 1e-8 * h0.ang().norm());
  EXPECT_GT(dp.stats().accepted, 10);
}

// With gravity the total T + V is conserved, and the linear momentum grows by M g t.
TEST(FreeFlight, GravityEnergyAndMomentumBalance) {
  const Tree t = sample_somta_tree();
  TreeData d(t);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  MbState s{0.0, tree_neutral(t), VecX(t.nv)};
  for (int i = 0; i < t.nv; ++i) s.v[i] = 2.0 * u(rng);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(t, q, v, VecX::Zero(t.nv), {}, d); };
  forward_kinematics(t, s.q, s.v, d);
  const double E0 = kinetic_energy(t, d) + gravity_potential(t, d);
  const Vec3 L0 = spatial_momentum_W(t, d).lin();
  Rk4Integrator rk(t);
  for (int i = 0; i < 3000; ++i) rk.step(f, 1e-4, s);
  forward_kinematics(t, s.q, s.v, d);
  const double E1 = kinetic_energy(t, d) + gravity_potential(t, d);
  // RK4 at 1e-4 s: energy error ~1e-10 relative per 0.3 s here; bound 1e-7 of the kinetic scale.
  EXPECT_LT(std::abs(E1 - E0), 1e-7 * std::abs(E0) + 1e-7);
  const Vec3 L1 = spatial_momentum_W(t, d).lin();
  EXPECT_LT((L1 - L0 - t.total_mass() * t.gravity_W * s.t).norm(), 1e-8 * t.total_mass() * 9.81 * 0.3);
}

}  // namespace
}  // namespace sim::mb

namespace sim::mb {
namespace {

// Same model and input, same bytes out (STYLE 14): two forced Hybrid III runs under DOPRI5.
TEST(Determinism, TwoRunsAreByteIdentical) {
  const Tree t = sample_hybrid3_tree();
  auto run = [&] {
    TreeData d(t);
    const AccelerationFn f = [&](double time, const VecX& q, const VecX& v, VecX& a) {
      VecX tau = -3.0 * v;
      tau.head<6>().setZero();
      tau[10] += 20 * std::sin(50 * time);
      a = aba(t, q, v, tau, {}, d);
    };
    MbState s{0.0, tree_neutral(t), VecX::Constant(t.nv, 0.5)};
    AdaptiveOptions o;
    o.atol = o.rtol = 1e-8;
    EmbeddedRungeKutta dp(t, o);
    dp.advance(f, s, 0.1);
    return s;
  };
  const MbState a = run(), b = run();
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_EQ(std::memcmp(a.q.data(), b.q.data(), sizeof(double) * a.q.size()), 0);
  EXPECT_EQ(std::memcmp(a.v.data(), b.v.data(), sizeof(double) * a.v.size()), 0);
}

}  // namespace
}  // namespace sim::mb
