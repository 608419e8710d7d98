#pragma once
// MuJoCo's RK4 (mj_step, integrator RK4) on a tree written by mujoco_oracle.h, in free flight or
// under the RootPulse of root_pulse.h (as xfrc_applied on the root body, set before each mj_step),
// and the trajectory comparison with seatsim's Rk4Integrator from the same state. Include only if
// __has_include(<mujoco/mujoco.h>).
#include "tests/multibody/mujoco_oracle.h"
#include "tests/multibody/root_pulse.h"

#include <algorithm>

namespace sim::mb::oracle {

class MujocoRk4 {
 public:
  // m, d: a model of t loaded by load_model, and its data (not owned). Step h [s].
  MujocoRk4(const MuJoCo& mj, mjModel* m, mjData* d, const Tree& t, const VecX& q0, const VecX& v0, double h,
            const RootPulse* pulse = nullptr)
      : mj_(mj), m_(m), d_(d), t_(t), pulse_(pulse), mass_(t.body_inertia[tree_root(t)].mass()) {
    m_->opt.timestep = h;
    m_->opt.integrator = mjINT_RK4;
    root_id_ = mj.name2id(m, mjOBJ_BODY, t.body_name[tree_root(t)].c_str());
    d_->time = 0.0;
    for (int i = 0; i < 6 * m_->nbody; ++i) d_->xfrc_applied[i] = 0.0;
    to_mujoco(t, q0, v0, d_);
  }

  // One mj_step. xfrc_applied is a force at the body's mass centre (xipos) and a torque, in W:
  // the pulse at arm_W from it is that force with the torque arm_W × F.
  void step() {
    if (pulse_) {
      const Vec3 F_W = pulse_->force_W(mass_, d_->time);
      const Vec3 M_W = pulse_->arm_W.cross(F_W);
      for (int k = 0; k < 3; ++k) {
        d_->xfrc_applied[6 * root_id_ + k] = F_W[k];
        d_->xfrc_applied[6 * root_id_ + 3 + k] = M_W[k];
      }
    }
    mj_.step(m_, d_);
  }
  // The state in seatsim's coordinates.
  void state(VecX& q, VecX& v) const { from_mujoco(t_, d_, q, v); }
  int root_id() const { return root_id_; }

 private:
  const MuJoCo& mj_;
  mjModel* m_;
  mjData* d_;
  const Tree& t_;
  const RootPulse* pulse_;
  double mass_;  // the root's, kg
  int root_id_ = -1;
};

// From the same (q0, v0), nstep steps of h [s] by both, in free flight (pulse null) or under the
// pulse: the largest differences of the final states (state_difference, in the chart at seatsim's
// state) and the largest over the whole run, checked every step.
struct TrajectoryComparison {
  StateDifference final_state, worst;
  double max_abs_v = 0.0;         // largest |v| seatsim reached (scale of the velocity difference)
  double max_curvature = 0.0;     // largest rotation_curvature along seatsim's trajectory, rad²/s³
};
inline TrajectoryComparison compare_trajectories(const MuJoCo& mj, mjModel* m, mjData* d, const Tree& t, const VecX& q0,
                                                 const VecX& v0, double h, int nstep, const RootPulse* pulse) {
  SeatsimRk4 ours(t, q0, v0, pulse);
  MujocoRk4 theirs(mj, m, d, t, q0, v0, h, pulse);
  TrajectoryComparison c;
  VecX q_mj, v_mj;
  for (int n = 0; n < nstep; ++n) {
    c.max_curvature = std::max(c.max_curvature, rotation_curvature(t, ours.state().v, ours.acceleration()));
    ours.step(h);
    theirs.step();
    theirs.state(q_mj, v_mj);
    const StateDifference e = state_difference(t, ours.state().q, ours.state().v, q_mj, v_mj);
    c.final_state = e;
    c.worst.q = std::max(c.worst.q, e.q);
    c.worst.v = std::max(c.worst.v, e.v);
    c.max_abs_v = std::max(c.max_abs_v, ours.state().v.cwiseAbs().maxCoeff());
  }
  return c;
}

}  // namespace sim::mb::oracle
