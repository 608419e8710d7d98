#pragma once
// The path of a belt from a start anchor to an end point over a sequence of contact ellipsoids:
// the shortest polyline that stays outside every ellipsoid (a frictionless belt slides to it).
//
// Method. N nodes p_0 … p_{N−1}, the ends fixed. Minimising Σ|p_{i+1} − p_i|² subject to every
// node lying outside every ellipsoid has, at its optimum, equal segment lengths and a second
// difference p_{i+1} − 2p_i + p_{i−1} that is zero on the free parts and along the surface normal
// on the wrapped parts: the discrete taut string, i.e. free straight parts, a discrete geodesic
// over each ellipsoid and tangent transitions. It is solved by projected successive
// over-relaxation: each node moves ω of the way to the mean of its neighbours, then a node inside
// an ellipsoid is projected to the closest surface point (exact, ellipsoid.h). Warm-started from
// the previous step's nodes (moved with the anchors and the bodies), few sweeps are needed.
//
// The side the belt passes on is chosen by the first path: each obstacle's wrap_side_E (a
// direction in the ellipsoid's frame, e.g. +x for a belt across the front of the pelvis) seeds a
// guide point on that side. On a convex body a free (frictionless) belt can slide continuously
// to another side; options.section_plane holds it in SOM-TA's planar section instead, whose side
// is then carried in W from step to step (WrapPathState::side_W).
//
// Accuracy. The chords between nodes cut below the surface, so the length is short of the true
// path by about Σ_arcs arc·(h/ρ)²/24 (h node spacing, ρ radius of curvature). The zero-load length
// is measured with the same discretisation, so elongations see only the change of this error.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/contact/ellipsoid.h"

namespace sim::restraint {

struct WrapObstacle {
  contact::Ellipsoid ellipsoid;                               // current pose in W
  Eigen::Vector3d wrap_side_E = Eigen::Vector3d::UnitX();     // side the belt passes, in E
};

struct WrapPathOptions {
  int nodes = 48;             // N ≥ 3, including both ends
  int max_sweeps = 20000;     // cap per solve
  double tolerance = 1e-9;    // m: stop when no node moves more than this in a sweep
  double relaxation = 0.0;    // ω in (0, 2); 0 = the SOR optimum for a chain, 2/(1 + sin(π/(N−1)))
  // SOM-TA's planar sections: keep the path in the plane through the start, the end and the
  // first obstacle's guide point (re-taken every solve, so it turns with the body). Without it
  // a frictionless belt may slide around the ellipsoid (under or behind the pelvis); with it the
  // path is the 2-D taut string around the section ellipse on the guide side.
  bool section_plane = false;
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct WrapPathState {
  std::vector<Eigen::Vector3d> nodes_W;  // (N) m, p_0 = start, p_{N−1} = end
  std::vector<int> touching;             // (N) index of the obstacle a node lies on, −1 if free
  // Warm start: the obstacle poses of the last solve. Before sweeping, nodes on an obstacle are
  // carried with its rigid motion and free nodes with the anchors' motion (blended by position),
  // so the sweeps only resolve the change of shape.
  std::vector<Eigen::Matrix3d> R_WE_prev;
  std::vector<Eigen::Vector3d> p_WE_prev;
  // The side the belt lies on, held in W between steps (section_plane only). A frictionless belt
  // does not turn with the body under it: when the pelvis pitches 60° forward over a lap belt the
  // belt stays across its front-top, it does not follow the pelvis's x axis round to the bottom
  // and slip off. Zero until the first commit: the obstacle's wrap_side_E is used.
  Eigen::Vector3d side_W = Eigen::Vector3d::Zero();
  // The side found by the last solve (centre → middle of the wrapped arc, or → the closest point
  // of a straight path, so that a body coming back is wrapped from the side the belt is on);
  // adopt_wrap_side makes it the held side once the step is accepted.
  Eigen::Vector3d side_found_W = Eigen::Vector3d::Zero();
  // The middle of the wrapped arc when the closed form (planar_wrap.h) gave the path: exactly on
  // the section, and on a symmetric occupant's plane of symmetry (a middle node need not be).
  std::optional<Eigen::Vector3d> arc_mid_W;
  int sweeps = 0;                        // used by the last solve
  bool converged = false;
  bool initialised() const { return !nodes_W.empty(); }
};

// (start, end, obstacles, options, state) → path in state, returns its length (m).
double solve_wrap_path(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                       std::span<const WrapObstacle> obstacles, const WrapPathOptions& options, WrapPathState& state);

// At an accepted step: the side found by the last solve becomes the side held for the next.
inline void adopt_wrap_side(WrapPathState& state) { state.side_W = state.side_found_W; }

// Length of a polyline (m).
double polyline_length(std::span<const Eigen::Vector3d> nodes);
// Point at arc length s from the start of a polyline (clamped to its ends).
Eigen::Vector3d polyline_point_at(std::span<const Eigen::Vector3d> nodes, double s);

}  // namespace sim::restraint
