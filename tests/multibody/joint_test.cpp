// Tests sim/multibody/joint_*.cpp: the manifold operations and the motion subspaces of each joint.
#include <gtest/gtest.h>

#include <random>

#include "sim/multibody/joint.h"
#include "sim/multibody/rotation.h"

namespace sim::mb {
namespace {

std::vector<Joint> all_joints() {
  return {JointFixed{}, JointHinge(Vec3(0.3, 1, -0.2)), JointSlider(Vec3(1, 2, 3)), JointBall{}, JointFree{},
          JointCardan(2), JointCardan(3), JointFlexionTorsion{}, JointPlanar{}, JointArcBeam(0.3)};
}

JointVector random_jv(int n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1, 1);
  JointVector x(n);
  for (int i = 0; i < n; ++i) x[i] = scale * u(rng);
  return x;
}

// q0 ⊕ (q1 ⊖ q0) = q1, and X_J of the neutral configuration is the identity.
TEST(Joint, DifferenceInvertsIntegrate) {
  std::mt19937 rng(1);
  for (const Joint& j : all_joints()) {
    const int nq = joint_nq(j), nv = joint_nv(j);
    std::vector<double> q0(nq), q1(nq), q2(nq);
    joint_neutral(j, q0.data());
    JointKinematics k;
    const JointVector zero = JointVector::Zero(nv);
    joint_calc(j, q0.data(), zero.data(), k);
    // The arc beam's child frame is at the end of the straight unloaded arc (joint_arc_beam.h).
    const Vec3 p0 = std::holds_alternative<JointArcBeam>(j) ? Vec3(0, 0, std::get<JointArcBeam>(j).rest_length) : Vec3::Zero();
    EXPECT_LT((k.X_J.R() - Mat3::Identity()).norm() + (k.X_J.p() - p0).norm(), 1e-15) << joint_type_name(j);
    const JointVector a = random_jv(nv, rng, 1.0), b = random_jv(nv, rng, 1.0);
    joint_integrate(j, q0.data(), a.data(), q0.data());
    joint_integrate(j, q0.data(), b.data(), q1.data());
    JointVector d(nv);
    joint_difference(j, q0.data(), q1.data(), d.data());
    EXPECT_LT((d - b).norm(), 1e-13) << joint_type_name(j);
    joint_integrate(j, q0.data(), d.data(), q2.data());
    for (int i = 0; i < nq; ++i) EXPECT_NEAR(q2[i], q1[i], 1e-14) << joint_type_name(j);
  }
}

// The joint velocity is the motion of the child frame: with q(t) = q0 ⊕ Δ(t), Δ̇ = chart_rate(Δ, v),
// the central difference of X_J gives the spatial velocity vJ = S v (in C). h = 1e-6: error
// ~h² + 1e-16/h ≈ 1e-10 -> tolerance 1e-8.
TEST(Joint, MotionSubspaceMatchesFiniteDifferenceOfPose) {
  std::mt19937 rng(2);
  for (const Joint& j : all_joints()) {
    const int nq = joint_nq(j), nv = joint_nv(j);
    if (nv == 0) continue;
    std::vector<double> q0(nq), qp(nq), qm(nq);
    joint_neutral(j, q0.data());
    const JointVector off = random_jv(nv, rng, 0.8);
    joint_integrate(j, q0.data(), off.data(), q0.data());
    const JointVector v = random_jv(nv, rng, 1.0);
    JointVector zero = JointVector::Zero(nv), rate(nv);
    joint_chart_rate(j, zero.data(), v.data(), rate.data());
    const double h = 1e-6;
    const JointVector dp = h * rate, dm = -h * rate;
    joint_integrate(j, q0.data(), dp.data(), qp.data());
    joint_integrate(j, q0.data(), dm.data(), qm.data());
    JointKinematics k0, kp, km;
    joint_calc(j, q0.data(), v.data(), k0);
    joint_calc(j, qp.data(), v.data(), kp);
    joint_calc(j, qm.data(), v.data(), km);
    const Mat3 Rdot = (kp.X_J.R() - km.X_J.R()) / (2 * h);
    const Vec3 pdot = (kp.X_J.p() - km.X_J.p()) / (2 * h);
    const Mat3 W = k0.X_J.R().transpose() * Rdot;
    const Vec3 w_C(W(2, 1), W(0, 2), W(1, 0));
    const Vec3 v_C = k0.X_J.R().transpose() * pdot;
    EXPECT_LT((w_C - k0.vJ.ang()).norm(), 1e-8) << joint_type_name(j);
    EXPECT_LT((v_C - k0.vJ.lin()).norm(), 1e-8) << joint_type_name(j);
    EXPECT_LT((Vec6(k0.S * v) - k0.vJ.vector()).norm(), 1e-14) << joint_type_name(j);
    // cJ = d/dt(S) v along the motion (central difference of S(q(t)) v).
    const Vec6 cJ_fd = (kp.S * v - km.S * v) / (2 * h);
    EXPECT_LT((cJ_fd - k0.cJ.vector()).norm(), 1e-8) << joint_type_name(j);
  }
}

TEST(Joint, FlexionTorsionAngles) {
  const JointFlexionTorsion ft;
  std::vector<double> q(4);
  // Bend 0.4 rad about x, then twist 0.3 rad about the bent z: α = 0.4, γ = 0.3, b = x.
  quat_to(Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX())) * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())), q.data());
  const FlexionTorsionAngles a = ft.angles(q.data());
  EXPECT_NEAR(a.flexion, 0.4, 1e-14);
  EXPECT_NEAR(a.torsion, 0.3, 1e-14);
  EXPECT_LT((a.bending_axis_J - Vec3::UnitX()).norm(), 1e-14);
  ft.neutral(q.data());
  const FlexionTorsionAngles z = ft.angles(q.data());
  EXPECT_EQ(z.flexion, 0.0);
  EXPECT_EQ(z.torsion, 0.0);
}

TEST(Joint, CardanAnglesAreTheCoordinates) {
  const JointCardan c(3);
  const double q[3] = {0.2, -0.5, 1.1}, v[3] = {0, 0, 0};
  JointKinematics k;
  c.calc(q, v, k);
  const CardanXYZ a = cardan_xyz(k.X_J.R());
  EXPECT_NEAR(a.phi, 0.2, 1e-14);
  EXPECT_NEAR(a.theta, -0.5, 1e-14);
  EXPECT_NEAR(a.psi, 1.1, 1e-14);
}

}  // namespace
}  // namespace sim::mb

#include "sim/multibody/kinematics.h"
#include "sim/multibody/sample_trees.h"
#include "sim/multibody/state_check.h"

namespace sim::mb {
namespace {

// Setting the root from world quantities round-trips through forward_kinematics.
TEST(Joint, FreeJointSettersRoundTrip) {
  const Tree t = sample_hybrid3_tree();
  TreeData d(t);
  VecX q = tree_neutral(t), v = VecX::Zero(t.nv);
  const Mat3 R = rotation_zyx({0.3, -0.2, 0.1});
  free_joint_set_pose(q.data(), R, Vec3(1, 2, 3));
  free_joint_set_velocity(v.data(), R, Vec3(0.1, -0.4, 0.2), Vec3(-12.0, 0.5, 0.0));
  forward_kinematics(t, q, v, d);
  EXPECT_LT((d.X_WB[0].R() - R).norm(), 1e-15);
  EXPECT_LT((w_WB_W(d, 0) - Vec3(0.1, -0.4, 0.2)).norm(), 1e-15);
  EXPECT_LT((v_WBo_W(d, 0) - Vec3(-12.0, 0.5, 0.0)).norm(), 1e-14);
  ball_joint_set_rotation(q.data() + t.body_q_adr[1], rot_y(0.3));
  forward_kinematics(t, q, v, d);
  EXPECT_LT((d.X_PB[1].R() - rot_y(0.3)).norm(), 1e-15);
}

// A NaN is reported with the body whose joint holds it.
TEST(StateCheck, NamesTheBodyOfTheBadEntry) {
  const Tree t = sample_hybrid3_tree();
  MbState s{0.25, tree_neutral(t), VecX::Zero(t.nv)};
  EXPECT_NO_THROW(check_state(t, s));
  s.v[t.body_v_adr[t.body("head")] + 1] = std::nan("");
  try {
    check_state(t, s);
    FAIL();
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.body(), "head");
    EXPECT_EQ(e.quantity(), "v[" + std::to_string(t.body_v_adr[t.body("head")] + 1) + "]");
    EXPECT_EQ(e.time(), 0.25);
  }
}

}  // namespace
}  // namespace sim::mb
