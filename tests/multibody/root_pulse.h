#pragma once
// A crash pulse as a load on a tree's root, and seatsim's RK4 under it: the forced case of the
// MuJoCo comparison (tests/multibody/mujoco_trajectory_test.cpp, bench/multibody_bench.cpp).
//
// The pulse is a triangular acceleration of peak `peak_g` g, rising to its peak at t_peak and back
// to zero at 2·t_peak (FAR 25.562's 16 g shape), applied as the force that would give the root
// segment alone that acceleration, F_W = m_root·peak_g·g₀·tri(t)·x̂ (a seat pan pushing the
// pelvis), at a point `arm_W` from the root's mass centre (a fixed offset in W, so the pulse also
// pitches the root). The limbs, on free joints without resistance, are dragged along and swing
// (joint rates reach 46 rad/s on the 12-segment tree, 137 rad/s at the 15-segment tree's light
// cardan limbs). The force is held over each step at its value at the step's start
// (a zero-order hold): MuJoCo holds xfrc_applied over an mj_step, so both integrators then solve
// the same ODE, smooth within each step.
#include <algorithm>
#include <cmath>
#include <random>
#include <variant>

#include "sim/core/units.h"
#include "sim/multibody/aba.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/point_kinematics.h"

namespace sim::mb::oracle {

struct RootPulse {
  double peak_g = 16.0;                  // g
  double t_peak = 0.05;                  // s
  Vec3 arm_W = Vec3(0.0, 0.0, -0.03);    // m, from the root's mass centre to the point of action

  // t -> F_W [N] on a root of mass `mass` [kg].
  Vec3 force_W(double mass, double t) const {
    const double shape = t <= 0.0 || t >= 2.0 * t_peak ? 0.0 : 1.0 - std::abs(t - t_peak) / t_peak;
    return Vec3(mass * peak_g * kStandardGravity * shape, 0.0, 0.0);
  }
};

inline int tree_root(const Tree& t) {
  for (int b = 0; b < t.nbody; ++b)
    if (t.body_parent[b] < 0) return b;
  return -1;
}

// The benchmark's initial state: every joint displaced from neutral by up to ±0.5 (rad or m, in
// its chart) and moving at up to ±1 rad/s or m/s, uniformly at random.
inline void random_state(const Tree& t, unsigned seed, VecX& q, VecX& v) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  VecX dq(t.nv);
  v.resize(t.nv);
  for (int i = 0; i < t.nv; ++i) {
    dq[i] = 0.5 * u(rng);
    v[i] = u(rng);
  }
  tree_integrate(t, tree_neutral(t), dq, q);
}

// seatsim's Rk4Integrator on t from (q0, v0) at t = 0, in free flight or under a RootPulse.
class SeatsimRk4 {
 public:
  SeatsimRk4(const Tree& t, const VecX& q0, const VecX& v0, const RootPulse* pulse = nullptr)
      : t_(t), d_(t), rk_(t), s_{0.0, q0, v0}, tau_(VecX::Zero(t.nv)), pulse_(pulse), root_(tree_root(t)),
        mass_(t.body_inertia[root_].mass()) {}

  // One step of h [s].
  void step(double h) {
    const Vec3 F_W = force_W();  // held over the step
    const AccelerationFn f = [&](double, const VecX& q, const VecX& v, VecX& a) { a = acceleration(q, v, F_W); };
    rk_.step(f, h, s_);
  }
  const MbState& state() const { return s_; }
  // v̇ at the current state (with the force the next step holds).
  VecX acceleration() { return acceleration(s_.q, s_.v, force_W()); }

 private:
  Vec3 force_W() const { return pulse_ ? pulse_->force_W(mass_, s_.t) : Vec3::Zero(); }
  VecX acceleration(const VecX& q, const VecX& v, const Vec3& F_W) {
    if (!pulse_) return aba(t_, q, v, tau_, {}, d_);
    forward_kinematics(t_, q, v, d_);
    f_ext_.assign(t_.nbody, Force::Zero());
    const Vec3 p_WRcm = point_position_W(d_, root_, t_.body_inertia[root_].mass_centre());
    add_point_force_W(t_, f_ext_, root_, p_WRcm + pulse_->arm_W, F_W);
    return aba(t_, q, v, tau_, f_ext_, d_);
  }

  const Tree& t_;
  TreeData d_;
  Rk4Integrator rk_;
  MbState s_;
  VecX tau_;
  BodyForces f_ext_;
  const RootPulse* pulse_;
  int root_;
  double mass_;  // the root's, kg
};

// max over the ball, flexion-torsion and free joints of |ω × ω̇| (rad²/s³), ω the joint's
// angular velocity coordinates (v) and ω̇ their rate: the size of the term MuJoCo's RK4 drops when
// it integrates rotations (docs/multibody.md).
inline double rotation_curvature(const Tree& t, const VecX& v, const VecX& vdot) {
  double w = 0.0;
  for (int b = 0; b < t.nbody; ++b) {
    const bool ball = std::holds_alternative<JointBall>(t.body_joint[b]) ||
                      std::holds_alternative<JointFlexionTorsion>(t.body_joint[b]) ||
                      std::holds_alternative<JointFree>(t.body_joint[b]);
    if (!ball) continue;
    const int a = t.body_v_adr[b];
    w = std::max(w, Vec3(v.segment<3>(a)).cross(Vec3(vdot.segment<3>(a))).norm());
  }
  return w;
}

// The largest differences between two states of t: of the joint coordinates in the chart at
// (q_a, v_a) (tree_difference: rotation-vector components, rad, for ball and free joints; angles
// and lengths otherwise) and of the velocities (rad/s, m/s).
struct StateDifference {
  double q = 0.0, v = 0.0;
};
inline StateDifference state_difference(const Tree& t, const VecX& q_a, const VecX& v_a, const VecX& q_b, const VecX& v_b) {
  VecX dq;
  tree_difference(t, q_a, q_b, dq);
  return {dq.cwiseAbs().maxCoeff(), (v_b - v_a).cwiseAbs().maxCoeff()};
}

}  // namespace sim::mb::oracle
