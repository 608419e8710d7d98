#pragma once
// OccupantSpec -> bodies of the solver's tree, its ellipsoids, accelerometers and load cells, the
// initial configuration in the sled, and its joint resistances.
//
// Frames: each segment becomes one body whose frame B is its joint's child frame Jc (origin at
// the joint centre), so that the RNEA joint force is the load across that joint, about its
// centre. The file's segment frame G is kept as (R_BG, p_BGo) for output.
#include "sim/solver/model.h"

namespace sim::solver {

// Appends occupant `spec` (index `index`) to m.tree, m.occupants, m.ellipsoids. Throws InputError
// (at `where`, key `key_path`) for what the solver cannot take. A `planar: xz` occupant (SOM-TA's
// 2-D model) gets a planar root in the sled's x-z plane and needs joints that move in it; its
// arc_beam joints become mb::JointArcBeam with SOM-TA's exponential laws (docs/solver.md).
void add_occupant(const OccupantSpec& spec, int index, const std::string& deck_file, Model& m);

// The initial (q, v) of every occupant: posture, deck joint angles and position in the sled at
// t = 0, moving with the sled (initial_velocity.h).
void initial_configuration(const Model& m, mb::VecX& q, mb::VecX& v);

// Joint resistances of every occupant; the SOM-TA hold torques are sized at configuration q.
void add_joint_resistances(const mb::VecX& q, Model& m);

}  // namespace sim::solver
