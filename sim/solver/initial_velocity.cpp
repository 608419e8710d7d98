#include "sim/solver/initial_velocity.h"

#include <Eigen/LU>
#include <stdexcept>

#include "sim/multibody/joint_free.h"
#include "sim/multibody/joint_planar.h"

namespace sim::solver {
namespace {

using mb::Mat3;
using mb::Vec3;

void set_root(const Model& m, int root, const Mat3& R_WB, const Vec3& w_WB_W, const Vec3& v_WBo_W, mb::VecX& v) {
  double* v_root = v.data() + m.tree.body_v_adr[root];
  if (std::holds_alternative<mb::JointPlanar>(m.tree.body_joint[root])) {
    const Mat3& R_WP = m.tree.body_X_tree[root].R();
    mb::planar_joint_set_velocity(v_root, R_WP.transpose() * R_WB, R_WP.transpose() * w_WB_W, R_WP.transpose() * v_WBo_W);
  } else {
    mb::free_joint_set_velocity(v_root, R_WB, w_WB_W, v_WBo_W);
  }
}

// A joint's generalised velocity for the deck's rate: a hinge's or arc beam's angle rate as it
// is; for a 3-DOF joint the v whose motion subspace gives the relative angular velocity w_C in
// the body frame (the joint's child frame).
void set_joint_rate(const mb::Joint& joint, const double* q, const Eigen::Vector3d& rate, const Mat3& R_BG, double* v) {
  if (std::holds_alternative<mb::JointHinge>(joint) || std::holds_alternative<mb::JointArcBeam>(joint)) {
    v[0] = rate[0];
    return;
  }
  const int nv = mb::joint_nv(joint);
  if (nv != 3) throw std::invalid_argument("a " + std::string(mb::joint_type_name(joint)) + " joint takes no rates");
  mb::JointKinematics k;
  const mb::JointVector zero = mb::JointVector::Zero(nv);
  mb::joint_calc(joint, q, zero.data(), k);
  const Mat3 S_ang = k.S.topRows<3>();
  const Eigen::FullPivLU<Mat3> lu(S_ang);
  if (lu.rank() < 3 || lu.rcond() < 1e-9)
    throw std::invalid_argument(std::string("a ") + mb::joint_type_name(joint) +
                                " joint at gimbal lock cannot take an arbitrary angular velocity");
  const Vec3 v_joint = lu.solve(R_BG * rate);
  for (int i = 0; i < 3; ++i) v[i] = v_joint[i];
}

}  // namespace

void set_initial_velocity(const Model& m, int occupant, const Mat3& R_WB, const Vec3& p_WBo, const mb::VecX& q,
                          mb::VecX& v) {
  const OccupantModel& occ = m.occupants[static_cast<size_t>(occupant)];
  const OccupantSpec& spec = m.occupant_specs[static_cast<size_t>(occupant)];
  const pulse::SledKinematics sled = m.pulse.at(0.0);
  const Vec3 w_WS_W = sled.R_WS * sled.w_WS_S;
  const Vec3 w_WB_W = w_WS_W + sled.R_WS * spec.w_SP;
  const Vec3 v_WBo_W = sled.v_WSo_W + w_WS_W.cross(p_WBo - sled.p_WSo_W) + sled.R_WS * spec.v_SP;
  set_root(m, occ.first_body, R_WB, w_WB_W, v_WBo_W, v);
  // Joint rates are relative: zero ones carry every segment with the root, the deck's come on top.
  for (int b = occ.first_body + 1; b < occ.first_body + occ.nbody; ++b) {
    double* v_b = v.data() + m.tree.body_v_adr[b];
    Eigen::Map<Eigen::VectorXd>(v_b, m.tree.body_nv[b]).setZero();
    const SegmentSpec& segment = spec.model.segments[static_cast<size_t>(b - occ.first_body)];
    if (!segment.joint) continue;
    const auto it = spec.joint_rates.find(segment.joint->name);
    if (it == spec.joint_rates.end()) continue;
    set_joint_rate(m.tree.body_joint[b], q.data() + m.tree.body_q_adr[b], it->second,
                   occ.R_BG[static_cast<size_t>(b - occ.first_body)], v_b);
  }
}

}  // namespace sim::solver
