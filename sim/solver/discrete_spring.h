#pragma once
// Discrete nonlinear springs (springs[i], docs/springs.md): a force along the line between two
// points, each a point of a body or of the sled, the helicopter-seat thesis's COMBIN39 elements
// (a crash tube, the three-slope seat-support webbing) and any strap or tether.
//
//   L = |p_1 − p_0|,  u = (p_1 − p_0)/L,  L0 the free length
//   x = L − L0 (tension) or L0 − L (compression), ẋ = ±u·(v_1 − v_0)
//   F = TabulatedContact(loading, unloading, hysteresis slope, elastic limit, damping) at (x, ẋ)
//       (sim/contact/tabulated_contact.h: 0 while x ≤ 0, never negative)
//   tension: +F u on end 0 and −F u on end 1; compression the opposite.
//
// A sled end carries its reaction into the sled, whose motion the pulse prescribes. The history
// (largest deformation, permanent set) is committed at accepted steps, as every other law's.
#include <Eigen/Core>

#include "sim/solver/model.h"

namespace sim::solver {

struct SpringResult {
  Eigen::Vector3d p_W[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // the ends in W, m
  Eigen::Vector3d f0_W = Eigen::Vector3d::Zero();  // force on end 0 (end 1 takes −f0_W), N
  double length = 0.0;        // m
  double deformation = 0.0;   // x, m (negative: slack)
  double rate = 0.0;          // ẋ, m/s
  double force = 0.0;         // F ≥ 0, N
};

// The spring's ends, deformation and force at the state's kinematics (fwd_position done).
SpringResult evaluate_spring(const Model& m, const struct State& s, size_t i);
// Its length now: the free length of a spring that gives none, taken when the pulse starts.
double spring_length(const Model& m, const struct State& s, size_t i);

}  // namespace sim::solver
