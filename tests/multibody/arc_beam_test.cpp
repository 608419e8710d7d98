// Tests sim/multibody/joint_arc_beam.cpp, joint_planar.cpp and joint_resistance_exponential.cpp:
// SOM-TA's 2-D deformable spine/neck element (SOM-TA 2.2, eqs. 22 and 40-44) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/multibody/aba.h"
#include "sim/multibody/energy.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/joint_resistance_exponential.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/multibody/rotation.h"
#include "sim/multibody/tree.h"
#include "sim/multibody/tree_data.h"

namespace sim::mb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// SOM-TA eq. 22 as printed: end 2 of an arc of length S with end tangent angles θ1, θ2 about +Y.
Vec3 eq22(double theta1, double theta2, double S) {
  const double d = theta2 - theta1, k = 2.0 * S / d * std::sin(d / 2.0);
  return {k * std::sin((theta2 + theta1) / 2.0), 0.0, k * std::cos((theta2 + theta1) / 2.0)};
}

TEST(ArcBeam, EndPositionIsSomtaEquation22) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 50; ++i) {
    const double theta1 = u(rng), phi = u(rng), S = 0.2 + 0.1 * u(rng);
    const JointArcBeam j(0.25);
    const double q[2] = {phi, S - 0.25}, v[2] = {0, 0};
    JointKinematics k;
    j.calc(q, v, k);
    // The J frame carries the start tangent θ1; the end tangent is θ1 + φ = θ2.
    const Vec3 p_W = rot_y(theta1) * k.X_J.p();
    EXPECT_LT((p_W - eq22(theta1, theta1 + phi, S)).norm(), 1e-15) << phi;
    EXPECT_LT((rot_y(theta1) * k.X_J.R() - rot_y(theta1 + phi)).norm(), 1e-15);
  }
}

// The series below |φ| = 0.05 joins the closed forms: S and cJ agree across the switch to the
// closed forms' own cancellation error there (~1e-16/φ³ ≈ 1e-12 in h1′, h2′; S ~1e-14).
TEST(ArcBeam, SeriesJoinsClosedForm) {
  const JointArcBeam j(0.3);
  const double v[2] = {2.0, -0.5};
  JointKinematics below, above;
  const double qb[2] = {0.05 * (1 - 1e-12), 0.01}, qa[2] = {0.05 * (1 + 1e-12), 0.01};
  j.calc(qb, v, below);
  j.calc(qa, v, above);
  EXPECT_LT((Eigen::MatrixXd(below.S) - Eigen::MatrixXd(above.S)).norm(), 1e-12);
  EXPECT_LT((below.cJ.vector() - above.cJ.vector()).norm(), 1e-11);
  // At φ = 0: the end straight ahead, the first column the rotation about y with the end moving
  // forward at s/2 per radian, the second the unit tangent.
  const double q0[2] = {0.0, 0.0};
  JointKinematics k;
  j.calc(q0, v, k);
  EXPECT_LT((k.X_J.p() - Vec3(0, 0, 0.3)).norm(), 1e-16);
  EXPECT_NEAR(k.S(3, 0), 0.15, 1e-16);
  EXPECT_NEAR(k.S(5, 1), 1.0, 1e-16);
}

TEST(ArcBeam, RejectsNonPositiveLength) {
  EXPECT_THROW(JointArcBeam(0.0), std::invalid_argument);
  EXPECT_THROW(JointArcBeam(-1.0), std::invalid_argument);
  EXPECT_THROW(ExponentialSpringDamper(0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ExponentialSpringDamper(1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ExponentialSpringDamper(1.0, 1.0, -1.0), std::invalid_argument);
}

// SOM-TA eqs. 40-44: F = A(e^{bx} − 1), C(0) = C0, C ∝ K; V′ = F (central difference, h = 1e-6:
// error ~h²·V‴ ≈ 1e-9 relative).
TEST(ExponentialLaw, IsEquation40WithEquation44Damping) {
  const ExponentialSpringDamper law(200.0, 30.0, 5.0);
  for (double x : {-0.05, -0.01, 0.0, 0.02, 0.07}) {
    EXPECT_NEAR(law.elastic(x), std::copysign(200.0 * (std::exp(30.0 * std::abs(x)) - 1.0), x), 1e-10);
    EXPECT_NEAR(law.damping(x) / law.stiffness(x), 5.0 / (200.0 * 30.0), 1e-15);
    EXPECT_NEAR(law.elastic(-x), -law.elastic(x), 1e-12);
    const double h = 1e-6;
    EXPECT_NEAR((law.potential(x + h) - law.potential(x - h)) / (2 * h), law.elastic(x), 1e-7 * (1 + std::abs(law.elastic(x))));
  }
  EXPECT_DOUBLE_EQ(law.damping(0.0), 5.0);
  EXPECT_DOUBLE_EQ(law.torque(0.01, 0.2), -law.elastic(0.01) - law.damping(0.01) * 0.2);
}

// A cantilevered arc beam from the world to one tip body.
struct Cantilever {
  Tree tree;
  ExponentialSpringDamper bending{50.0, 2.0, 0.0}, axial{2000.0, 40.0, 0.0};  // N·m, 1/rad; N, 1/m
  double s0 = 0.25;  // m
  Cantilever(double mass, double c, double I) {
    tree.gravity_W.setZero();
    tree.add_body("tip", -1, JointArcBeam(s0), Transform(), SpatialInertia::from_mass_centre(mass, Vec3(0, 0, c), Vec3(I, I, I).asDiagonal()));
  }
  // Generalized force of the beam law plus an end force F_W at the arc end and a couple M_W.
  VecX residual(const VecX& q, const Vec3& F_W, const Vec3& M_W) const {
    TreeData d(tree);
    forward_kinematics(tree, q, VecX::Zero(2), d);
    const MatX Jp = point_jacobian_W(tree, d, 0, Vec3::Zero()), Jb = body_jacobian_W(tree, d, 0);
    VecX r = Jp.transpose() * F_W + Jb.topRows<3>().transpose() * M_W;
    r[0] += bending.torque(q[0], 0.0);
    r[1] += axial.torque(q[1], 0.0);
    return r;
  }
  // Newton on the residual with a central-difference Jacobian (converges quadratically; 40
  // iterations are far more than enough for these smooth laws).
  VecX equilibrium(const Vec3& F_W, const Vec3& M_W) const {
    VecX q = VecX::Zero(2);
    for (int it = 0; it < 40; ++it) {
      const VecX r = residual(q, F_W, M_W);
      MatX J(2, 2);
      for (int k = 0; k < 2; ++k) {
        VecX qp = q, qm = q;
        qp[k] += 1e-7, qm[k] -= 1e-7;
        J.col(k) = (residual(qp, F_W, M_W) - residual(qm, F_W, M_W)) / 2e-7;
      }
      q -= J.lu().solve(r);
    }
    return q;
  }
};

// Cantilever statics against the element law: Newton's answer is the closed form to 1e-9 (the
// FD Jacobian only slows convergence; the residual itself is exact).
TEST(ArcBeam, CantileverUnderEndLoadDeformsAsTheElementLawSays) {
  const Cantilever c(1.0, 0.05, 1e-3);
  // Axial end load P along the tangent (compression): straight, δ = −ln(1 + P/A)/b.
  const double P = 300.0;
  VecX q = c.equilibrium(Vec3(0, 0, -P), Vec3::Zero());
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  EXPECT_NEAR(q[1], -std::log(1.0 + P / 2000.0) / 40.0, 1e-9);
  // Pure end couple M about y (flexion): φ = ln(1 + M/A)/b, no extension, the end on eq. 22's arc.
  const double M = 20.0;
  q = c.equilibrium(Vec3::Zero(), Vec3(0, M, 0));
  const double phi = std::log(1.0 + M / 50.0) / 2.0;
  EXPECT_NEAR(q[0], phi, 1e-9);
  EXPECT_NEAR(q[1], 0.0, 1e-12);
  TreeData d(c.tree);
  forward_kinematics(c.tree, q, VecX::Zero(2), d);
  EXPECT_LT((d.X_WB[0].p() - eq22(0.0, phi, c.s0)).norm(), 1e-9);
  // Transverse end force F (a shear load): by virtual work on eq. 22's end x = s(1 − cos φ)/φ,
  // z = s sin φ/φ, the law's moment is F ∂x/∂φ and its axial force F ∂x/∂s. ∂x/∂φ at φ → 0 is s/2:
  // a uniform-curvature arc carries the mean of the cantilever's linear moment diagram.
  const double F = 100.0;
  q = c.equilibrium(Vec3(F, 0, 0), Vec3::Zero());
  const double p = q[0], s = c.s0 + q[1];
  const double dx_dphi = s * (std::sin(p) / p - (1.0 - std::cos(p)) / (p * p)), dx_ds = (1.0 - std::cos(p)) / p;
  EXPECT_NEAR(c.bending.elastic(p), F * dx_dphi, 1e-8);
  EXPECT_NEAR(c.axial.elastic(q[1]), F * dx_ds, 1e-8);
  EXPECT_GT(p, 0.05);  // a real, nonlinear deflection (F s/2 = 12.5 N·m against A = 50 N·m)
}

// Zero crossings of x(t) sampled every h, linearly interpolated.
std::vector<double> crossings(const std::vector<double>& x, double h) {
  std::vector<double> t;
  for (size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1] < 0) != (x[i] < 0)) t.push_back(h * (i - 1 + x[i - 1] / (x[i - 1] - x[i])));
  return t;
}

// Small-amplitude period of one coordinate of the cantilever released from q0 at rest (RK4).
double measured_period(const Cantilever& c, const VecX& q0, int coordinate, double h, double t_end) {
  MbState st;
  st.q = q0;
  st.v = VecX::Zero(2);
  TreeData d(c.tree);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) {
    const VecX tau = Eigen::Vector2d(c.bending.torque(q[0], v[0]), c.axial.torque(q[1], v[1]));
    a = aba(c.tree, q, v, tau, {}, d);
  };
  Rk4Integrator rk(c.tree);
  std::vector<double> x;
  while (st.t < t_end) {
    x.push_back(st.q[coordinate]);
    rk.step(f, h, st);
  }
  const std::vector<double> z = crossings(x, h);
  EXPECT_GE(z.size(), 6u);
  return 2.0 * (z.back() - z.front()) / static_cast<double>(z.size() - 1);
}

// A pendulum through the arc joint: body of mass m with its mass centre c beyond the arc end.
// At φ = 0 the mass centre moves at (s₀/2 + c)·φ̇ across and δ̇ along the beam, uncoupled, so
//   bending ω² = A_b b_b / (I + m (s₀/2 + c)²),   axial ω² = A_a b_a / m.
// Amplitudes 1e-4 rad and 1e-6 m keep the exponential's stiffening (b x < 1e-3) and the
// geometric coupling (~φ²) below 1e-4 relative; RK4 at 200 steps per period errs ~1e-9.
TEST(ArcBeam, PendulumHasTheSmallAnglePeriodOfTheStiffness) {
  const double m = 2.0, cg = 0.08, I = 0.01;
  const Cantilever c(m, cg, I);
  const double Ieff = I + m * std::pow(c.s0 / 2 + cg, 2);
  const double T_bend = 2 * kPi * std::sqrt(Ieff / (50.0 * 2.0)), T_axial = 2 * kPi * std::sqrt(m / (2000.0 * 40.0));
  EXPECT_NEAR(measured_period(c, Eigen::Vector2d(1e-4, 0.0), 0, T_bend / 200, 5 * T_bend), T_bend, 2e-4 * T_bend);
  EXPECT_NEAR(measured_period(c, Eigen::Vector2d(0.0, 1e-6), 1, T_axial / 200, 5 * T_axial), T_axial, 2e-4 * T_axial);
}

// A free 2-D chain: planar root, an arc beam, a hinge about y, a second arc beam.
struct PlanarChain {
  Tree tree;
  std::vector<ExponentialSpringDamper> laws;  // (φ, δ) of each beam, undamped
  std::vector<int> beam_v;                    // first v index of each beam
  PlanarChain() {
    const auto inertia = [](double m, const Vec3& c, const Vec3& I) { return SpatialInertia::from_mass_centre(m, c, I.asDiagonal()); };
    const int pelvis = tree.add_body("pelvis", -1, JointPlanar{}, Transform(rot_x(0.3), Vec3(0.1, 0.2, 1.0)),
                                     inertia(20, Vec3(0.02, 0, 0.05), Vec3(0.2, 0.15, 0.1)));
    const int torso = tree.add_body("torso", pelvis, JointArcBeam(0.28), Transform(Mat3::Identity(), Vec3(-0.005, 0, 0.1)),
                                    inertia(25, Vec3(0.02, 0, 0.1), Vec3(0.3, 0.25, 0.2)));
    tree.add_body("arm", torso, JointHinge(Vec3::UnitY()), Transform(Mat3::Identity(), Vec3(0, -0.19, 0.15)),
                  inertia(4, Vec3(0, 0, -0.15), Vec3(0.03, 0.03, 0.005)));
    tree.add_body("head", torso, JointArcBeam(0.12), Transform(Mat3::Identity(), Vec3(-0.02, 0, 0.15)),
                  inertia(5, Vec3(0.03, 0, 0.08), Vec3(0.02, 0.025, 0.015)));
    laws = {{30.0, 3.0, 0.0}, {20000.0, 30.0, 0.0}, {6.0, 3.0, 0.0}, {5000.0, 30.0, 0.0}};
    beam_v = {tree.body_v_adr[1], tree.body_v_adr[3]};
  }
  VecX tau(const VecX& q, const VecX& v) const {
    VecX t = VecX::Zero(tree.nv);
    for (size_t b = 0; b < beam_v.size(); ++b)
      for (int k = 0; k < 2; ++k) t[beam_v[b] + k] = laws[2 * b + k].torque(q[beam_v[b] + k], v[beam_v[b] + k]);
    return t;
  }
  double energy(const VecX& q, const VecX& v, TreeData& d) const {
    forward_kinematics(tree, q, v, d);
    double e = kinetic_energy(tree, d) + gravity_potential(tree, d);
    for (size_t b = 0; b < beam_v.size(); ++b)
      for (int k = 0; k < 2; ++k) e += laws[2 * b + k].potential(q[beam_v[b] + k]);
    return e;
  }
};

// With zero damping, kinetic + gravity + stored beam energy is constant. Large motion (the beams
// bend ~0.3 rad and the whole chain tumbles); EmbeddedRungeKutta at 1e-10 keeps the drift ~1e-9 J
// of ~60 J moved between forms, so 1e-7 relative would fail on any wrong S or cJ term.
TEST(ArcBeam, UndampedChainConservesEnergy) {
  const PlanarChain c;
  MbState st;
  st.q = VecX::Zero(c.tree.nq);
  st.v = VecX::Zero(c.tree.nv);
  st.v << 2.0, 0.5, 3.0, 4.0, 0.3, -6.0, 5.0, -0.2;
  TreeData d(c.tree);
  const double e0 = c.energy(st.q, st.v, d);
  const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = aba(c.tree, q, v, c.tau(q, v), {}, d); };
  AdaptiveOptions o;
  o.atol = o.rtol = 1e-10;
  EmbeddedRungeKutta dp(c.tree, o);
  double swing = 0.0, moved = 0.0;
  for (double t = 0.01; t <= 1.0 + 1e-12; t += 0.01) {
    dp.advance(f, st, t);
    swing = std::max(swing, std::abs(st.q[c.beam_v[0]]));
    const double e = c.energy(st.q, st.v, d);
    moved = std::max(moved, e - kinetic_energy(c.tree, d) - gravity_potential(c.tree, d));  // stored in the beams
    EXPECT_NEAR(e, e0, 1e-7 * std::abs(e0)) << "t = " << t;
  }
  EXPECT_GT(swing, 0.1);
  EXPECT_GT(moved, 1.0);  // joules through the beams' springs
}

// The plane holds: under random 3-D point forces the chain's bodies keep their y and turn about y
// only, to round-off (1e-12 m over ~1 m of motion), because every joint moves in the plane.
TEST(ArcBeam, PlanarChainStaysInItsPlane) {
  const PlanarChain c;
  MbState st;
  st.q = VecX::Zero(c.tree.nq);
  st.v = VecX::Zero(c.tree.nv);
  st.v << 1.0, 0.5, 2.0, 1.0, 0.3, -3.0, 2.0, -0.2;
  TreeData d(c.tree);
  forward_kinematics(c.tree, st.q, st.v, d);
  std::vector<Transform> X0 = d.X_WB;
  const Mat3 R_WP = rot_x(0.3);  // the plane's frame; its normal is R_WP ŷ
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-100, 100);
  std::vector<Vec3> F(c.tree.nbody);
  for (Vec3& x : F) x = Vec3(u(rng), u(rng), u(rng));
  const AccelerationFn f = [&](double t, const VecX& q, const VecX& v, VecX& a) {
    forward_kinematics(c.tree, q, v, d);
    BodyForces fx;
    for (int b = 0; b < c.tree.nbody; ++b) add_point_force_W(c.tree, fx, b, d.X_WB[b].p(), std::cos(5 * t) * F[b]);
    a = aba(c.tree, q, v, c.tau(q, v), fx, d);
  };
  Rk4Integrator rk(c.tree);
  double travel = 0.0;
  for (int i = 0; i < 2000; ++i) rk.step(f, 5e-4, st);
  forward_kinematics(c.tree, st.q, st.v, d);
  const Vec3 n_W = R_WP * Vec3::UnitY();
  for (int b = 0; b < c.tree.nbody; ++b) {
    travel = std::max(travel, (d.X_WB[b].p() - X0[b].p()).norm());
    EXPECT_NEAR(n_W.dot(d.X_WB[b].p() - X0[b].p()), 0.0, 1e-12) << c.tree.body_name[b];
    EXPECT_LT((d.X_WB[b].R() * Vec3::UnitY() - n_W).norm(), 1e-12) << c.tree.body_name[b];
  }
  EXPECT_GT(travel, 0.3);
}

}  // namespace
}  // namespace sim::mb
