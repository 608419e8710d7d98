#include "sim/fe/seat_model.h"

#include <algorithm>

namespace sim::fe {
namespace {

int find(const std::vector<int>& ids, int id) {
  const auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

}  // namespace

int SeatModel::node_index(int id) const { return find(node_id, id); }
int SeatModel::beam_index(int id) const { return find(beam_id, id); }
int SeatModel::absorber_index(int id) const { return find(absorber_id, id); }

SeatState initial_state(const SeatModel& m) {
  SeatState s;
  s.node_u_W.assign(m.nnode, Eigen::Vector3d::Zero());
  s.node_R_W.assign(m.nnode, Eigen::Matrix3d::Identity());
  s.prescribed_rotation.assign(m.ndof(), 0.0);
  s.node_v_W.assign(m.nnode, Eigen::Vector3d::Zero());
  s.node_w_W.assign(m.nnode, Eigen::Vector3d::Zero());
  s.node_a_W.assign(m.nnode, Eigen::Vector3d::Zero());
  s.node_alpha_W.assign(m.nnode, Eigen::Vector3d::Zero());
  for (int e = 0; e < m.nbeam; ++e)
    s.beam_history.push_back(initial_beam_history(m.section[m.beam_section[e]], static_cast<int>(m.beam_release[e].cols())));
  s.absorber_stroke.assign(m.nabsorber, 0.0);
  s.beam_open.assign(m.nbeam, 0);
  s.dof_held.assign(m.ndof(), 0);
  s.beam_result.assign(m.nbeam, BeamResult{});
  s.absorber_force.assign(m.nabsorber, 0.0);
  s.reaction = Eigen::VectorXd::Zero(m.ndof());
  s.external_load = Eigen::VectorXd::Zero(m.ndof());
  s.user_load = Eigen::VectorXd::Zero(m.ndof());
  s.ws.beam_trial.resize(m.nbeam);
  s.ws.absorber_trial.assign(m.nabsorber, 0.0);
  s.ws.absorber_trial_force.assign(m.nabsorber, 0.0);
  s.ws.f_int = Eigen::VectorXd::Zero(m.ndof());
  s.ws.K = Eigen::MatrixXd::Zero(m.ndof(), m.ndof());
  return s;
}

SeatCheckpoint checkpoint(const SeatState& s) {
  return {s.time,          s.node_u_W,      s.node_R_W,      s.prescribed_rotation, s.beam_history,
          s.absorber_stroke, s.beam_open,    s.ruptures,      s.dof_held,            s.beam_result,
          s.absorber_force, s.reaction,      s.external_load, s.user_load};
}

void restore(const SeatCheckpoint& c, SeatState& s) {
  s.time = c.time;
  s.node_u_W = c.node_u_W;
  s.node_R_W = c.node_R_W;
  s.prescribed_rotation = c.prescribed_rotation;
  s.beam_history = c.beam_history;
  s.absorber_stroke = c.absorber_stroke;
  s.beam_open = c.beam_open;
  s.ruptures = c.ruptures;
  s.dof_held = c.dof_held;
  s.beam_result = c.beam_result;
  s.absorber_force = c.absorber_force;
  s.reaction = c.reaction;
  s.external_load = c.external_load;
  s.user_load = c.user_load;
  s.ws.factor.valid = false;
}

}  // namespace sim::fe
