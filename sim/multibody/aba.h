#pragma once
// Articulated-body algorithm (RBDA §7.3, Table 7.1): forward dynamics in O(nbody)
//   (q, v, tau, f_ext_W) -> qdd                                                      (nv)
// tau: generalized forces on the joints (nv) [N, N·m]; f_ext_W: spatial forces per body in W
// (may be empty). Gravity is tree.gravity_W. Also leaves forward_kinematics' results and
// the kinematic body accelerations A_WB (as forward_acceleration would) in d.
#include "sim/multibody/rnea.h"

namespace sim::mb {

VecX aba(const Tree& tree, const VecX& q, const VecX& v, const VecX& tau, const BodyForces& f_ext_W, TreeData& d);

// The same with d already holding forward_kinematics at (q, v), as after a caller's own
// position and force stages: passes 1–3 without computing the kinematics again.
VecX aba_from_kinematics(const Tree& tree, const VecX& tau, const BodyForces& f_ext_W, TreeData& d);
// The same into qdd (resized to nv), which allocates nothing once qdd has its size: for the
// solver's evaluations, one per RK4 stage.
void aba_from_kinematics(const Tree& tree, const VecX& tau, const BodyForces& f_ext_W, TreeData& d, VecX& qdd);

}  // namespace sim::mb
