#pragma once
// The seat-pan accelerometer under each occupant: the DRI input (SOM-TA 4.4.2.3: "z̈ is the
// seat-pan acceleration component parallel to the vertebral column") and the seat-pan
// deceleration of MIL-S-85510.
//
//   <occ>.seat_pan.position.{x,y,z}   the point in S (m): an FE seat's node (occupants[i].seat_pan_node)
//                                     as the seat deforms and strokes, or the middle of a rigid
//                                     seat's pan at its place (fixed)
//   <occ>.seat_pan.accel.{x,y,z}      its kinematic acceleration in W, in S axes (m/s², gravity
//                                     not included, as sled.accel): z is along the seat's z axis,
//                                     the spine of an upright occupant
//
// The acceleration is formed after the run from the sampled positions r(t) in S and the sled's
// exact motion (a_So, ω, α of the pulse at each sample):
//
//   a = a_So + α × r + ω × (ω × r) + 2 ω × ṙ + r̈
//
// with ṙ and r̈ by central differences over the channel interval Δt (second-order one-sided at
// the ends). A rigid pan's r is constant, so its acceleration is the sled's at that point, exact;
// an FE node's r̈ is the mean of its acceleration over ±Δt (a triangle weight), which is what an
// accelerometer sampled at 1/Δt after an anti-aliasing filter would see of the seat's
// vibration, and what the CFC 60 filter of the criteria then smooths further.
#include "sim/core/recording.h"
#include "sim/solver/model.h"

namespace sim::solver {

// The pan point of occupant `o` in S at the state's seat deformation (m).
Eigen::Vector3d seat_pan_position_S(const Model& m, const struct State& s, const OccupantModel& o);

// Adds the <occ>.seat_pan.accel.{x,y,z} channels of every occupant that has a seat pan, from its
// position channels. Needs at least 4 samples; with fewer, no acceleration channel is added.
void add_seat_pan_accelerations(const Model& m, Recording& rec);

}  // namespace sim::solver
