#pragma once
// Body points a deck asks to be written (occupants[i].output_points): for a point Q of body B,
//
//   <occ>.<name>.position.{x,y,z}   m
//   <occ>.<name>.velocity.{x,y,z}   m/s
//   <occ>.<name>.accel.{x,y,z}      m/s², kinematic (gravity not included, unlike an accelerometer)
//
// frame world: p_WQ, v_WQ, a_WQ in W axes. frame sled: the motion of Q relative to the sled frame
// S, in S axes, what a film of the sled test measures. With r the point in S, ω and α the sled's
// angular velocity and acceleration (in S), and the classical relative-motion identities,
//
//   r     = R_WSᵀ (p_WQ − p_WSo)
//   ṙ     = R_WSᵀ (v_WQ − v_WSo) − ω × r
//   r̈     = R_WSᵀ (a_WQ − a_WSo) − α × r − ω × (ω × r) − 2 ω × ṙ
//
// (the same identity seat_pan.h inverts). A point with a CFC has its channels filtered after the
// run at that SAE J211 class (sim/criteria/cfc_filter.h), and the class stays on the channel.
#include <Eigen/Core>

#include "sim/core/recording.h"
#include "sim/solver/model.h"

namespace sim::solver {

struct PointMotion {
  Eigen::Vector3d position, velocity, acceleration;
};

// The motion of the point in its frame; needs evaluate() for the state (accelerations).
PointMotion point_motion(const struct State& s, const OutputPointModel& point);

// Filters the channels of every output point that names a CFC, in place, and marks them with
// the class. Needs the recording's uniform channel interval and at least 3 samples.
void filter_output_points(const Model& m, Recording& rec);

}  // namespace sim::solver
