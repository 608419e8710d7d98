#include "sim/solver/joint_resistance_model.h"

#include <Eigen/Geometry>

namespace sim::solver {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

JointResistanceState initial_resistance_state(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                                              const mb::VecX& q) {
  JointResistanceState s;
  for (const CoordinateResistance& c : m.coordinates) {
    const double x = q[c.q_index];
    s.human.push_back(mb::SomtaHumanJointState{x, false});
    mb::TabulatedDofState tab{x, 0.0};
    if (const auto* t = std::get_if<mb::TabulatedDof>(&c.law)) tab = t->initial_state(x);
    s.tabulated.push_back(tab);
    s.friction_anchor.push_back(x);
  }
  if (m.cone) s.cone_anchor = m.cone->relative_orientation(tree, d, m.body);
  if (m.flexion_torsion) s.flexion_torsion = m.flexion_torsion->initial_state(q.data() + m.q_adr);
  return s;
}

double coordinate_load(const JointResistanceModel& m, const JointResistanceState& s, size_t i, const mb::VecX& q,
                       const mb::VecX& v) {
  const CoordinateResistance& c = m.coordinates[i];
  const double x = q[c.q_index], x_dot = v[c.v_index];
  return -std::visit(Overloaded{[&](const mb::LinearSpringDamper& law) { return law.torque(x, x_dot); },
                                [&](const mb::SomtaDummyJoint& law) { return law.torque(x, x_dot, s.friction_anchor[i]); },
                                [&](const mb::SomtaHumanJoint& law) { return law.torque(x, x_dot, s.human[i]); },
                                [&](const mb::TabulatedDof& law) { return law.torque(x, x_dot, s.tabulated[i]); },
                                [&](const mb::ExponentialSpringDamper& law) { return law.torque(x, x_dot); }},
                     c.law);
}

void add_joint_resistance(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                          const JointResistanceState& s, const mb::VecX& q, const mb::VecX& v, mb::VecX& qfrc) {
  for (size_t i = 0; i < m.coordinates.size(); ++i) qfrc[m.coordinates[i].v_index] -= coordinate_load(m, s, i, q, v);
  if (m.cone) mb::add_joint_torque(tree, d, m.body, m.cone->torque_on_child_W(tree, d, m.body, s.cone_anchor), qfrc);
  if (m.ball_linear) {
    const Eigen::Quaterniond q_JC(q[m.q_adr], q[m.q_adr + 1], q[m.q_adr + 2], q[m.q_adr + 3]);
    const Eigen::AngleAxisd aa(q_JC);
    const mb::Vec3 phi = aa.angle() * aa.axis();  // the same in J and C: it is the rotation's own axis
    qfrc.segment<3>(m.v_adr) += -m.ball_linear->stiffness * phi - m.ball_linear->damping * v.segment<3>(m.v_adr);
  }
  if (m.flexion_torsion)
    qfrc.segment<3>(m.v_adr) += m.flexion_torsion->torque_C(q.data() + m.q_adr, v.data() + m.v_adr, s.flexion_torsion);
}

void commit_joint_resistance(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                             JointResistanceState& s, const mb::VecX& q) {
  for (size_t i = 0; i < m.coordinates.size(); ++i) {
    const CoordinateResistance& c = m.coordinates[i];
    if (const auto* h = std::get_if<mb::SomtaHumanJoint>(&c.law)) h->commit(q[c.q_index], s.human[i]);
    if (const auto* t = std::get_if<mb::TabulatedDof>(&c.law)) t->commit(q[c.q_index], s.tabulated[i]);
    if (const auto* f = std::get_if<mb::SomtaDummyJoint>(&c.law))
      s.friction_anchor[i] = f->committed_anchor(q[c.q_index], s.friction_anchor[i]);
  }
  if (m.cone) s.cone_anchor = m.cone->committed_anchor(tree, d, m.body, s.cone_anchor);
  if (m.flexion_torsion) m.flexion_torsion->commit(q.data() + m.q_adr, s.flexion_torsion);
}

}  // namespace sim::solver
