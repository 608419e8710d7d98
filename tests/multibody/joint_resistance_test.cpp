// Tests sim/multibody/joint_resistance_*.cpp and the energy/accelerometer helpers they feed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/multibody/aba.h"
#include "sim/multibody/accelerometer.h"
#include "sim/multibody/energy.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/joint_resistance_cone.h"
#include "sim/multibody/joint_resistance_linear.h"
#include "sim/multibody/joint_resistance_somta_dummy.h"
#include "sim/multibody/joint_resistance_somta_human.h"
#include "sim/multibody/joint_resistance_tabulated.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/rotation.h"

namespace sim::mb {
namespace {

// A horizontal Hybrid III lower arm on a lateral hinge at the elbow (madymo digest §3: 2.318 kg,
// CG 0.146 m from the elbow, 0.0339 kg·m² about the CG). Gravity pulls θ positive.
struct Forearm {
  Tree tree;
  double m = 2.318, L = 0.146, I_cg = 0.0339;
  Forearm() {
    tree.add_body("forearm", -1, JointHinge(Vec3::UnitY()), Transform(),
                  SpatialInertia::from_mass_centre(m, Vec3(L, 0, 0), Vec3(0.01, I_cg, I_cg).asDiagonal()));
  }
  double gravity_moment() const { return m * kStandardGravity * L; }
  double pivot_inertia() const { return I_cg + m * L * L; }
};

// Simulates the forearm from rest at θ = 0 under gravity and the joint torque τ(θ, θ̇) for T s
// with RK4 at h; returns θ(T).
template <class TorqueFn>
double drop(const Forearm& fa, TorqueFn tau, double T, double h, const std::function<void(double)>& commit = {}) {
  TreeData d(fa.tree);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
    a = aba(fa.tree, q, v, VecX::Constant(1, tau(q[0], v[0])), {}, d);
  };
  MbState s{0.0, VecX::Zero(1), VecX::Zero(1)};
  Rk4Integrator rk(fa.tree);
  const int n = static_cast<int>(std::lround(T / h));
  for (int i = 0; i < n; ++i) {
    rk.step(f, h, s);
    if (commit) commit(s.q[0]);
  }
  return s.q[0];
}

// ---- SOM-TA dummy joint ----

// The torso rule (2 g) hold torque holds a 1 g load: the stick spring (k = M_D/θ_s) gives under
// half its limit, so the arm comes to rest at the static deflection θ_s/2 and stays there (no
// creep). ω = √(k/I) = 96 rad/s and ζ = ω·t_c/2 = 0.096: the release transient decays as
// e^(−ζωt), to 1e-4 of itself by 1 s; cos θ ≈ 1 at 0.25° is 1e-5.
TEST(SomtaDummyJoint, HoldTorqueHoldsOneGLoadWithoutCreep) {
  const Forearm fa;
  TreeData d(fa.tree);
  forward_kinematics(fa.tree, VecX::Zero(1), VecX::Zero(1), d);
  const double M_D = somta_hold_torque(fa.tree, d, 0, kSomtaTorsoLoadFactor);
  EXPECT_NEAR(M_D, 2 * fa.gravity_moment(), 1e-12);
  SomtaDummyJointParams p;
  p.hold_torque = M_D;
  const SomtaDummyJoint joint(p);
  double anchor = 0.0;
  const auto tau = [&](double th, double thd) { return joint.torque(th, thd, anchor); };
  const auto commit = [&](double th) { anchor = joint.committed_anchor(th, anchor); };
  const double sag = drop(fa, tau, 1.0, 1e-4, commit);
  EXPECT_NEAR(sag, 0.5 * p.stick_angle, 1e-3 * 0.5 * p.stick_angle);
  EXPECT_EQ(anchor, 0.0);  // it never slipped
  const double sag_later = drop(fa, tau, 2.0, 1e-4, commit);
  EXPECT_NEAR(sag_later, sag, 1e-4 * sag);
  const double free_fall = drop(fa, [](double, double) { return 0.0; }, 0.5, 1e-4);
  EXPECT_GT(free_fall, 1.0);
}

// A hold torque of half the gravity moment G cannot hold the arm. With an undamped stick spring
// (t_c = 0) the motion is, in closed form for small angles: the spring phase
// θ = (G/k)(1 − cos ωt) until kθ = M_D (cos ωt₁ = 1 − M_D/G), then sliding at exactly M_D:
// θ = θ_s + θ̇₁(t − t₁) + (G − M_D)(t − t₁)²/(2I). At 0.1 s, θ ≈ 0.12 rad: cos θ ≈ 0.993 lowers the
// net torque by up to 1.4 %, the displacement by about half that; 1 %.
TEST(SomtaDummyJoint, LoadAboveTheHoldTorqueSlidesAtIt) {
  const Forearm fa;
  SomtaDummyJointParams p;
  p.hold_torque = 0.5 * fa.gravity_moment();
  p.stick_time = 0.0;
  const SomtaDummyJoint joint(p);
  double anchor = 0.0;
  const double T = 0.1;
  const double th = drop(fa, [&](double x, double xd) { return joint.torque(x, xd, anchor); }, T, 1e-4,
                         [&](double x) { anchor = joint.committed_anchor(x, anchor); });
  const double G = fa.gravity_moment(), I = fa.pivot_inertia(), k = p.hold_torque / p.stick_angle;
  const double w = std::sqrt(k / I), t1 = std::acos(1.0 - p.hold_torque / G) / w;
  const double rate1 = G / (I * w) * std::sin(w * t1), dt = T - t1;
  const double expected = p.stick_angle + rate1 * dt + 0.5 * (G - p.hold_torque) / I * dt * dt;
  EXPECT_NEAR(th, expected, 0.01 * expected);
  EXPECT_NEAR(anchor, th - p.stick_angle, 1e-12);  // the anchor followed the slip
}

// The cubic limit curve (fig. 9): zero at the start angle, ΔM at β, zero slope at the start,
// C¹ into the linear part, and a joint moving fast into its limit resists with M_D + ΔM = M_L at β.
TEST(SomtaDummyJoint, CubicRiseValuesAtStartAndLimit) {
  SomtaDummyJointParams p;
  p.hold_torque = 5.0;
  p.upper = {100 * kDegree, 142 * kDegree, 45.0, -1};  // elbow, Table 6 β = 142°; M_L = 50 N·m
  p.lower = {0.0, 10 * kDegree, 20.0, 500.0};
  const SomtaDummyJoint j(p);
  const LimitSide& up = p.upper;
  EXPECT_EQ(j.elastic(100 * kDegree), 0.0);
  EXPECT_NEAR(j.elastic(142 * kDegree), 45.0, 1e-12);
  EXPECT_NEAR(j.elastic(121 * kDegree), 45.0 / 8, 1e-12);  // s = 1/2 -> ΔM/8
  EXPECT_EQ(up.slope(100 * kDegree), 0.0);
  const double w = 42 * kDegree;
  EXPECT_NEAR(up.slope(142 * kDegree - 1e-12), 3 * 45.0 / w, 1e-6);
  EXPECT_NEAR(up.slope(142 * kDegree + 1e-12), 3 * 45.0 / w, 1e-12);
  EXPECT_NEAR(j.elastic(143 * kDegree), 45.0 + 3 * 45.0 / w * kDegree, 1e-9);
  EXPECT_NEAR(j.torque(142 * kDegree, 10.0, 0.0), -(50.0 + 0.0), 1e-9);  // sliding: |F| = M_D
  EXPECT_NEAR(j.elastic(-10 * kDegree), -20.0, 1e-12);
  EXPECT_NEAR(j.elastic(-11 * kDegree), -20.0 - 500.0 * kDegree, 1e-9);
  // Friction resists motion in either direction; at rest it restores only within the stick give
  // (k = M_D/θ_s), and never beyond M_D.
  EXPECT_EQ(j.torque(0.3, 0.0, 0.3), 0.0);
  EXPECT_LT(j.torque(0.3, 1.0, 0.3), 0.0);
  EXPECT_GT(j.torque(0.3, -1.0, 0.3), 0.0);
  EXPECT_NEAR(j.torque(0.3 + 0.25 * p.stick_angle, 0.0, 0.3), -0.25 * 5.0, 1e-12);
  EXPECT_NEAR(j.torque(0.3 + 3.0 * p.stick_angle, 0.0, 0.3), -5.0, 1e-12);
  EXPECT_NEAR(j.committed_anchor(0.3 + 3.0 * p.stick_angle, 0.3), 0.3 + 2.0 * p.stick_angle, 1e-15);
  EXPECT_EQ(j.committed_anchor(0.3 + 0.5 * p.stick_angle, 0.3), 0.3);
  SomtaDummyJointParams bad = p;
  bad.upper.start_angle = 150 * kDegree;
  EXPECT_THROW(SomtaDummyJoint{bad}, std::invalid_argument);
  bad = p;
  bad.stick_angle = 0;
  EXPECT_THROW(SomtaDummyJoint{bad}, std::invalid_argument);
}

// ---- SOM-TA human joint: muscle tone ----

TEST(SomtaHumanJoint, ToneHoldsSmallLoadAndIsLostBeyondBreakaway) {
  const Forearm fa;
  for (double factor : {4.0, 0.5}) {
    SomtaHumanJointParams p;
    p.damping = 0.05;
    p.tone_torque = factor * fa.gravity_moment();
    p.tone_breakaway = 0.05;
    const SomtaHumanJoint j(p);
    SomtaHumanJointState st = j.initial_state(0.0);
    const double th = drop(fa, [&](double q, double qd) { return j.torque(q, qd, st); }, 0.5, 1e-4,
                           [&](double q) { j.commit(q, st); });
    if (factor > 1) {
      // M′ = 4 M_g: static deflection δ/4, at most δ/2 even without damping: the tone holds.
      EXPECT_FALSE(st.tone_lost);
      EXPECT_LT(th, 0.5 * p.tone_breakaway);
    } else {
      EXPECT_TRUE(st.tone_lost);
      EXPECT_GT(th, 0.5);
    }
  }
}

// ---- MADYMO tabulated characteristic with hysteresis ----

// Linear loading k x, unloading slope k_h = 4k from X back to 0 (u ≡ 0): the loop is the triangle
// between the loading line and the unloading line, area kX²/2·(1 − k/k_h). Driven in 2·10⁴ small
// increments with a commit after each, the trapezoid work equals it to O(dx) at the one kink.
TEST(TabulatedDof, HysteresisLoopDissipatesItsArea) {
  const double k = 300.0, X = 0.6;
  TabulatedDofParams p;
  p.loading = Table1D({-1, 1}, {-k, k}, Table1D::Outside::Linear);
  p.hysteresis_slope = 4 * k;
  const TabulatedDof dof(p);
  TabulatedDofState s = dof.initial_state(0.0);
  const int n = 10000;
  double W = 0.0, x = 0.0, T = dof.elastic(0.0, s);
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i) {
      const double x1 = pass == 0 ? X * (i + 1) / n : X * (n - i - 1) / n;
      const double T1 = dof.elastic(x1, s);
      W += 0.5 * (T + T1) * (x1 - x);
      dof.commit(x1, s);
      x = x1;
      T = T1;
    }
  const double area = 0.5 * k * X * X * (1 - 0.25);
  EXPECT_NEAR(W, area, 1e-3 * area);  // one kink of size k_h·dx: error ≤ k_h dx² ≈ 4e-6 relative
  EXPECT_EQ(T, 0.0);
  // Elastic without hysteresis: the same cycle does no net work.
  TabulatedDofParams pe;
  pe.loading = p.loading;
  const TabulatedDof el(pe);
  EXPECT_FALSE(el.hysteretic());
  EXPECT_EQ(el.elastic(0.3, el.initial_state(0.0)), 0.3 * k);
}

// Random closed paths from the unloaded state never return work, for the Hybrid III hip flexion
// curve (fn 1, madymo digest §4.2), with a hysteresis slope and with an unloading table.
TEST(TabulatedDof, NeverCreatesEnergyOnClosedPaths) {
  const Table1D hip({-1.6, -0.6, 0, 0.9, 1.0, 2.0}, {-552, -52, 0, 68, 96, 596}, Table1D::Outside::Linear);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int variant = 0; variant < 2; ++variant) {
    TabulatedDofParams p;
    p.loading = hip;
    if (variant == 0) p.hysteresis_slope = 1500.0;
    else p.unloading = Table1D({-2, 0, 2}, {-150, 0, 150}, Table1D::Outside::Linear);
    const TabulatedDof dof(p);
    for (int path = 0; path < 20; ++path) {
      TabulatedDofState s = dof.initial_state(0.0);
      double x = 0.0, T = 0.0, W = 0.0;
      std::vector<double> turns;
      for (int i = 0; i < 6; ++i) turns.push_back(1.8 * u(rng));
      turns.push_back(0.0);
      for (double target : turns) {
        const int n = 4000;
        const double x0 = x;
        for (int i = 1; i <= n; ++i) {
          const double x1 = x0 + (target - x0) * i / n;
          const double T1 = dof.elastic(x1, s);
          W += 0.5 * (T + T1) * (x1 - x);
          dof.commit(x1, s);
          x = x1;
          T = T1;
        }
      }
      // Trapezoid error at the kinks: ~k_h·dx² per kink ≈ 1e-4 J at most; work scale ~100 J.
      EXPECT_GT(W, -1e-3) << "variant " << variant << " path " << path;
      EXPECT_NEAR(T, 0.0, 1e-9);
    }
  }
}

// ---- locked DOF and linear spring ----

// A critically damped 200 Hz lock under the 1 g gravity moment deflects by M_g/k and no more
// (critically damped step: no overshoot; 1 % for the RK4 error at ωh = 0.13).
TEST(LockedDof, DoesNotMove) {
  const Forearm fa;
  const LinearSpringDamper lock = locked_dof(fa.pivot_inertia(), 200.0, 0.0);
  const double static_deflection = fa.gravity_moment() / lock.stiffness;
  double max_th = 0.0;
  TreeData d(fa.tree);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
    a = aba(fa.tree, q, v, VecX::Constant(1, lock.torque(q[0], v[0])), {}, d);
  };
  MbState s{0.0, VecX::Zero(1), VecX::Zero(1)};
  Rk4Integrator rk(fa.tree);
  for (int i = 0; i < 2000; ++i) {
    rk.step(f, 1e-4, s);
    max_th = std::max(max_th, std::abs(s.q[0]));
  }
  EXPECT_LT(static_deflection, 3e-5);  // "does not move": 0.0017° under its full 1 g load
  EXPECT_LT(max_th, 1.01 * static_deflection);
  EXPECT_NEAR(s.q[0], static_deflection, 0.01 * static_deflection);
  EXPECT_THROW(locked_dof(0.0, 200.0, 0.0), std::invalid_argument);
}

// The work of the joint forces, integrated from generalized_power, closes the energy balance of a
// damped spring pendulum: (T + V)(t) − (T + V)(0) = ∫ qfrcᵀ v dt. Trapezoid on RK4 steps of 1e-4 s:
// error ~h²/12·|P̈|·t ≈ 1e-9 J against ~1 J.
TEST(Energy, JointWorkClosesTheBalance) {
  const Forearm fa;
  const LinearSpringDamper sd(5.0, 0.3, 0.0);
  TreeData d(fa.tree);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
    a = aba(fa.tree, q, v, VecX::Constant(1, sd.torque(q[0], v[0])), {}, d);
  };
  MbState s{0.0, VecX::Constant(1, -0.4), VecX::Constant(1, 3.0)};
  auto mech = [&](const MbState& st) {
    forward_kinematics(fa.tree, st.q, st.v, d);
    return kinetic_energy(fa.tree, d) + gravity_potential(fa.tree, d);
  };
  auto power = [&](const MbState& st) { return generalized_power(VecX::Constant(1, sd.torque(st.q[0], st.v[0])), st.v); };
  const double E0 = mech(s);
  double W = 0.0, P = power(s);
  Rk4Integrator rk(fa.tree);
  for (int i = 0; i < 10000; ++i) {
    rk.step(f, 1e-4, s);
    const double P1 = power(s);
    W += 0.5 * (P + P1) * 1e-4;
    P = P1;
  }
  EXPECT_NEAR(mech(s) - E0, W, 1e-6);
  EXPECT_LT(W, -0.1);  // it did dissipate, through spring and damper
}

// ---- ball joint on its bending cone (SOM-TA eqs. 23-24) ----

// A 1 kg thorax on a ball joint at the world origin, its mass centre 0.2 m up its z axis; no gravity.
Tree thorax_on_a_ball() {
  Tree t;
  t.gravity_W.setZero();
  t.add_body("thorax", -1, JointBall{}, Transform(), SpatialInertia::from_mass_centre(1, Vec3(0, 0, 0.2), Mat3::Identity() * 0.1));
  return t;
}

TEST(BallJointResistance, ConeAngleAxisAndPlanarEquivalence) {
  const Tree t = thorax_on_a_ball();
  TreeData d(t);
  BallJointResistanceParams p;
  p.bending.hold_torque = 3.0;
  p.bending.damping = 0.7;
  p.bending.upper = {0.2, 40 * kDegree, 100.0, -1};  // back, Table 6 β = 40°
  const BallJointResistance cone(p);
  const SomtaDummyJoint planar(p.bending);
  for (double th : {0.1, 0.5, 0.8}) {
    for (double thd : {0.0, 0.02, -1.5}) {
      VecX q(4);
      quat_to(Quat(Eigen::AngleAxisd(th, Vec3::UnitX())), q.data());
      forward_kinematics(t, q, Vec3(thd, 0, 0), d);
      const BendingCone c = bending_cone(d, -1, 0, p.axis_parent_P, p.axis_child_C);
      EXPECT_NEAR(c.angle, th, 1e-14);
      // Bending in a fixed plane about x: the cone model is the planar SOM-TA joint on θ, both
      // stuck at the straight position, and both at a quarter of the stick give from it.
      for (double stuck : {0.0, th - 0.25 * p.bending.stick_angle}) {
        const Vec3 tau = cone.torque_on_child_W(t, d, 0, Quat(Eigen::AngleAxisd(stuck, Vec3::UnitX())));
        EXPECT_NEAR(tau.x(), planar.torque(th, thd, stuck), 1e-12) << th << " " << thd;
        EXPECT_NEAR(tau.y(), 0.0, 1e-12);
        EXPECT_NEAR(tau.z(), 0.0, 1e-12);
      }
    }
  }
  // Robust at β = 0: finite, and only the rate terms act.
  VecX q0 = tree_neutral(t);
  forward_kinematics(t, q0, Vec3(0.0, 1e-12, 0.0), d);
  const Vec3 tau0 = cone.torque_on_child_W(t, d, 0, Quat::Identity());
  EXPECT_TRUE(tau0.allFinite());
  const double k = 3.0 / p.bending.stick_angle;  // the stick spring; its damping is k·t_c
  EXPECT_NEAR(tau0.y(), -(k * p.bending.stick_time + 0.7) * 1e-12, 1e-20);
  // Twist about the segment axis.
  BallJointResistanceParams pt = p;
  pt.twist_stiffness = 20.0;
  const BallJointResistance twisted(pt);
  VecX qt(4);
  quat_to(Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())), qt.data());
  forward_kinematics(t, qt, Vec3::Zero(), d);
  EXPECT_NEAR(twisted.twist_angle(t, d, 0), 0.3, 1e-14);
  // Stuck where it is: the friction adds nothing, and twist is not its business.
  EXPECT_LT((twisted.torque_on_child_W(t, d, 0, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()))) - Vec3(0, 0, -6.0)).norm(), 1e-12);
  EXPECT_LT((twisted.torque_on_child_W(t, d, 0, Quat::Identity()) - Vec3(0, 0, -6.0)).norm(), 1e-12);
  // The generalized force of the pair is the torque in the child frame on the ball's DOFs.
  VecX qfrc = VecX::Zero(3);
  add_joint_torque(t, d, 0, Vec3(1, 2, 3), qfrc);
  EXPECT_LT((qfrc - d.X_WB[0].R().transpose() * Vec3(1, 2, 3)).norm(), 1e-14);
}

// A ball joint bent and twisted well past its stick give: the committed anchor keeps exactly θ_s of
// bending deflection (so the friction at rest is M_D, the sliding torque), no twist, and a second
// commit leaves it where it is.
TEST(BallJointResistance, CommitKeepsTheStickGiveAndDropsTheTwist) {
  const Tree t = thorax_on_a_ball();
  TreeData d(t);
  BallJointResistanceParams p;
  p.bending.hold_torque = 3.0;  // no limit curve: the friction alone
  const BallJointResistance cone(p);
  VecX q(4);
  quat_to(Quat(Eigen::AngleAxisd(0.5, Vec3::UnitX()) * Eigen::AngleAxisd(0.3, Vec3::UnitZ())), q.data());
  forward_kinematics(t, q, Vec3::Zero(), d);
  const Quat a = cone.committed_anchor(t, d, 0, Quat::Identity());
  EXPECT_NEAR(cone.torque_on_child_W(t, d, 0, a).norm(), 3.0, 1e-12);
  Quat delta = a.conjugate() * cone.relative_orientation(t, d, 0);
  if (delta.w() < 0) delta.coeffs() = -delta.coeffs();
  const Eigen::AngleAxisd aa(delta);
  EXPECT_NEAR(aa.angle(), p.bending.stick_angle, 1e-12);
  EXPECT_NEAR(aa.axis().dot(p.axis_child_C), 0.0, 1e-12);  // no twist left
  EXPECT_LT(cone.committed_anchor(t, d, 0, a).angularDistance(a), 1e-12);
}


// ---- virtual accelerometer ----

TEST(Accelerometer, ReadsPlusOneGAtRestAndZeroInFreeFall) {
  Tree t;
  t.add_body("seat", -1, JointFixed{}, Transform::rotation(Eigen::AngleAxisd(0.4, Vec3::UnitX()).toRotationMatrix()),
             SpatialInertia::from_mass_centre(1, Vec3::Zero(), Mat3::Identity()));
  t.add_body("head", -1, JointFree{}, Transform(), SpatialInertia::from_mass_centre(4.5, Vec3(0.01, 0, 0.05), Mat3::Identity() * 0.02));
  TreeData d(t);
  const VecX q = tree_neutral(t), v = VecX::Zero(t.nv);
  aba(t, q, v, VecX::Zero(t.nv), {}, d);
  const AccelerometerReading rest = accelerometer(t, d, 0, Vec3(0.1, 0.2, 0.3));
  EXPECT_LT(rest.a_resultant, 1e-14);
  EXPECT_NEAR(rest.specific_resultant, kStandardGravity, 1e-14);
  EXPECT_LT((d.X_WB[0].R() * rest.specific_B - Vec3(0, 0, kStandardGravity)).norm(), 1e-14);  // reads "up"
  const AccelerometerReading fall = accelerometer(t, d, 1, Vec3(0.01, 0, 0.05));
  EXPECT_NEAR(fall.a_resultant, kStandardGravity, 1e-13);
  EXPECT_LT(fall.specific_resultant, 1e-13);
}

}  // namespace
}  // namespace sim::mb

#include "sim/multibody/joint_resistance_flexion_torsion.h"

namespace sim::mb {
namespace {

// A Hybrid III head on an elastic flexion-torsion neck (madymo digest §4.3 fns 3 and 4), no
// gravity or damping, set tumbling: kinetic + elastic energy is conserved, which holds only if the
// torques are the exact gradients of the table potentials (∂α/∂ω, ∂γ/∂ω). RK4 at 1e-5 s over
// 0.2 s: relative drift 1.6e-8 observed (the tables' kinks cost accuracy; the z-axis torsion
// torque instead of the exact gradient gives 4e-2); bound 1e-6.
// MADYMO joint friction (one TabulatedDof with a flat zero table, F = 2 G on the forearm): held at
// the stick spring's static deflection θ_s/2, as the SOM-TA hold torque is (same closed form).
TEST(TabulatedDof, FrictionHoldsALoadBelowIt) {
  const Forearm fa;
  TabulatedDofParams p;
  p.loading = Table1D({-1, 1}, {0, 0});
  p.friction = 2 * fa.gravity_moment();
  const TabulatedDof dof(p);
  TabulatedDofState st = dof.initial_state(0.0);
  const double sag = drop(fa, [&](double x, double xd) { return dof.torque(x, xd, st); }, 1.0, 1e-4,
                          [&](double x) { dof.commit(x, st); });
  EXPECT_NEAR(sag, 0.5 * p.stick_angle, 1e-3 * 0.5 * p.stick_angle);
  EXPECT_EQ(st.anchor, 0.0);
}

// The flexion-torsion friction acts on the whole relative rotation: at rest, stuck at an
// orientation past the stick give, it pulls back with exactly F about the deflection's axis; a
// commit leaves θ_s of give.
TEST(FlexionTorsionResistance, FrictionIsCappedAndItsAnchorSlides) {
  TabulatedDofParams flex, tors;
  flex.loading = Table1D({0, 1}, {0, 0});
  tors.loading = Table1D({-1, 1}, {0, 0});
  const double F = 2.0;
  const FlexionTorsionResistance neck(flex, tors, 0.0, F);
  VecX q(4);
  quat_to(Quat::Identity(), q.data());
  FlexionTorsionResistanceState st = neck.initial_state(q.data());  // stuck at the neutral pose
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  quat_to(Quat(Eigen::AngleAxisd(0.2, axis)), q.data());
  const Vec3 w = Vec3::Zero();
  const Vec3 tau = neck.torque_C(q.data(), w.data(), st);
  EXPECT_NEAR(tau.norm(), F, 1e-12);
  EXPECT_NEAR(tau.normalized().dot(axis), -1.0, 1e-12);
  neck.commit(q.data(), st);
  const Quat left = st.friction_anchor.conjugate() * quat_from(q.data());
  EXPECT_NEAR(Eigen::AngleAxisd(left).angle(), StickSlipFriction{}.stick_angle, 1e-12);
}

TEST(FlexionTorsionResistance, ElasticNeckConservesEnergy) {
  TabulatedDofParams flex, tors;
  flex.loading = Table1D({0, 0.021, 0.39, 0.5, 0.59, 0.66, 0.68, 0.71, 1.71}, {0, 4.7, 30, 40.6, 53.7, 71.1, 77.7, 84.8, 538},
                         Table1D::Outside::Linear);
  tors.loading = Table1D({-1, -0.175, 0.175, 1}, {-103, -28, 28, 103}, Table1D::Outside::Linear);
  const FlexionTorsionResistance neck(flex, tors, 0.0, 0.0);
  Tree t;
  t.gravity_W.setZero();
  t.add_body("head", -1, JointFlexionTorsion{}, Transform(),
             SpatialInertia::from_mass_centre(4.535, Vec3(0.014, 0, 0.05), Vec3(0.0159, 0.024, 0.0221).asDiagonal()));
  TreeData d(t);
  FlexionTorsionResistanceState st = neck.initial_state(tree_neutral(t).data());
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
    a = aba(t, q, v, VecX(neck.torque_C(q.data(), v.data(), st)), {}, d);
  };
  MbState s{0.0, tree_neutral(t), Vec3(15.0, 22.0, 10.0)};
  auto energy = [&] {
    forward_kinematics(t, s.q, s.v, d);
    return kinetic_energy(t, d) + neck.elastic_potential(s.q.data());
  };
  const double E0 = energy();
  Rk4Integrator rk(t);
  double max_flex = 0.0, max_tors = 0.0;
  for (int i = 0; i < 20000; ++i) {
    rk.step(f, 1e-5, s);
    const FlexionTorsionAngles a = JointFlexionTorsion{}.angles(s.q.data());
    max_flex = std::max(max_flex, a.flexion);
    max_tors = std::max(max_tors, std::abs(a.torsion));
  }
  EXPECT_LT(std::abs(energy() - E0) / E0, 1e-6);
  EXPECT_GT(max_flex, 0.3);  // both characteristics were exercised
  EXPECT_GT(max_tors, 0.1);
}

}  // namespace
}  // namespace sim::mb

namespace sim::mb {
namespace {

// History committed through the AcceptedStepFn of the adaptive integrators gives the same motion
// as fine fixed RK4 steps with a commit after each: a forearm swinging on a hysteretic elbow.
// The band model is only piecewise smooth, so the fixed-step reference has O(h) kinks: at
// h = 1e-5 s, 1e-4 rad covers them (a lost commit gives differences of order 0.1 rad).
TEST(TabulatedDof, CommitThroughAdaptiveIntegratorCallbacks) {
  const Forearm fa;
  TabulatedDofParams p;
  p.loading = Table1D({-1, 1}, {-40, 40}, Table1D::Outside::Linear);
  p.hysteresis_slope = 160.0;
  const TabulatedDof dof(p);
  auto simulate = [&](int method) {
    TabulatedDofState st = dof.initial_state(0.0);
    TreeData d(fa.tree);
    const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
      a = aba(fa.tree, q, v, VecX::Constant(1, dof.torque(q[0], v[0], st)), {}, d);
    };
    const AcceptedStepFn commit = [&](const MbState& s) { dof.commit(s.q[0], st); };
    MbState s{0.0, VecX::Zero(1), VecX::Constant(1, 4.0)};
    if (method == 0) {
      Rk4Integrator rk(fa.tree);
      for (int i = 0; i < 50000; ++i) {
        rk.step(f, 1e-5, s);
        commit(s);
      }
    } else if (method == 1) {
      AdaptiveOptions o;
      o.atol = 1e-9;
      o.rtol = 1e-9;
      o.h_max = 1e-4;
      EmbeddedRungeKutta dp(fa.tree, o);
      dp.advance(f, s, 0.5, commit);
    } else {
      AdamsOptions o;
      o.h = o.h_min = o.h_max = 1e-5;
      o.atol = 1e9;
      AdamsMoulton4 abm(fa.tree, o);
      abm.advance(f, s, 0.5, commit);
    }
    return s.q[0];
  };
  const double ref = simulate(0);
  EXPECT_NEAR(simulate(1), ref, 1e-4);
  EXPECT_NEAR(simulate(2), ref, 1e-4);
}

}  // namespace
}  // namespace sim::mb
