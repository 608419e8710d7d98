#pragma once
// The occupants' velocities at t = 0: each rides on its sled as a rigid point set (the sled's
// velocity and attitude rate carry every body, v = v_S + ω_S × r), plus the deck's velocity and
// angular velocity of the root relative to the sled, and the deck's joint rates.
#include "sim/solver/model.h"

namespace sim::solver {

// Sets occupant `occupant`'s part of v (nv) for its root's pose (R_WB, p_WBo) at t = 0 and the
// joint coordinates q. Throws std::invalid_argument when the deck's rates do not fit the joints:
// a planar root given motion out of its plane, a 3-DOF joint whose angles cannot carry the given
// angular velocity (a cardan joint at gimbal lock).
void set_initial_velocity(const Model& m, int occupant, const mb::Mat3& R_WB, const mb::Vec3& p_WBo, const mb::VecX& q,
                          mb::VecX& v);

}  // namespace sim::solver
