#pragma once
// The solver's side of the MADYMO multi-segment belts (Model::multi_belts, restraint::SegmentBelt):
// where the path points are, the body points fitted after seating, and one evaluation.
#include <vector>

#include <Eigen/Core>

#include "sim/solver/model.h"
#include "sim/solver/state.h"

namespace sim::solver {

// Point i of multi belt k in W: an anchor where its frame or seat node has it, or its body point.
Eigen::Vector3d multi_belt_point_W(const Model& m, const State& s, size_t k, size_t i);

// The points of multi belt k in W, in path order (for snapshots).
std::vector<Eigen::Vector3d> multi_belt_path_W(const Model& m, const State& s, size_t k);

// Fits every multi belt to the current pose (fwd_position done): the body points where the
// webbing crosses each body, then unstretched webbing.
void fit_multi_belts(const Model& m, State& s);

// Multi belt k at the current pose into s.multi_belt_result[k]; the retractor's vehicle sensor
// feels the sled's acceleration.
void evaluate_multi_belt(const Model& m, State& s, size_t k);

}  // namespace sim::solver
