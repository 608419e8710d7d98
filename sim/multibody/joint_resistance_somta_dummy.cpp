#include "sim/multibody/joint_resistance_somta_dummy.h"

#include <cmath>
#include <stdexcept>

#include "sim/multibody/energy.h"

namespace sim::mb {

SomtaDummyJoint::SomtaDummyJoint(const SomtaDummyJointParams& p) : p_(p), friction_(p.friction()) {
  friction_.validate("SomtaDummyJoint");
  if (!(p.damping >= 0.0) || !std::isfinite(p.damping)) throw std::invalid_argument("SomtaDummyJoint: damping must be >= 0");
  p.upper.validate("SomtaDummyJoint.upper");
  p.lower.validate("SomtaDummyJoint.lower");
}

double SomtaDummyJoint::friction(double theta, double theta_dot, double anchor) const {
  return -friction_.torque(theta - anchor, theta_dot);
}

double SomtaDummyJoint::torque(double theta, double theta_dot, double anchor) const {
  return -(friction(theta, theta_dot, anchor) + elastic(theta) + p_.damping * theta_dot);  // SOM-TA eq. 30, per joint
}

double SomtaDummyJoint::committed_anchor(double theta, double anchor) const {
  return theta - friction_.committed_deflection(theta - anchor);
}

double somta_hold_torque(const Tree& tree, const TreeData& d, int body, double load_factor) {
  if (body < 0 || body >= tree.nbody) throw std::invalid_argument("somta_hold_torque: no body " + std::to_string(body));
  if (!(load_factor >= 0.0)) throw std::invalid_argument("somta_hold_torque: load_factor must be >= 0");
  const double m = subtree_mass(tree, body);
  const Vec3 lever = subtree_mass_centre_W(tree, d, body) - d.X_WB[body].p();
  return load_factor * lever.cross(m * tree.gravity_W).norm();
}

}  // namespace sim::mb
