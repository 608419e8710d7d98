#pragma once
// A joint is one of the joint types, each in its own file with its own calc. The algorithms call
// the dispatchers below (std::visit), so no loop ever branches on the joint type (Pinocchio's
// visitor; STYLE "What seatsim takes" 9).
//
// Every joint type provides, with q its nq coordinates and v, Δ its nv velocity/chart coordinates:
//   calc(q, v, JointKinematics&)   X_J, S, vJ, cJ
//   neutral(q)                     the reference configuration
//   integrate(q, Δ, q_out)         q ⊕ Δ: move along the manifold (exponential map for rotations)
//   difference(q0, q1, Δ)          Δ with q0 ⊕ Δ = q1
//   chart_rate(Δ, v, Δ̇)            Δ̇ of the chart centred at q when the joint moves with velocity v
#include <variant>

#include "sim/multibody/joint_arc_beam.h"
#include "sim/multibody/joint_ball.h"
#include "sim/multibody/joint_cardan.h"
#include "sim/multibody/joint_fixed.h"
#include "sim/multibody/joint_flexion_torsion.h"
#include "sim/multibody/joint_free.h"
#include "sim/multibody/joint_hinge.h"
#include "sim/multibody/joint_planar.h"
#include "sim/multibody/joint_slider.h"

namespace sim::mb {

using Joint = std::variant<JointFixed, JointHinge, JointSlider, JointBall, JointFree, JointCardan, JointFlexionTorsion,
                           JointPlanar, JointArcBeam>;

inline int joint_nq(const Joint& j) { return std::visit([](const auto& x) { return x.nq(); }, j); }
inline int joint_nv(const Joint& j) { return std::visit([](const auto& x) { return x.nv(); }, j); }
inline const char* joint_type_name(const Joint& j) { return std::visit([](const auto& x) { return x.type_name(); }, j); }
inline void joint_calc(const Joint& j, const double* q, const double* v, JointKinematics& k) {
  std::visit([&](const auto& x) { x.calc(q, v, k); }, j);
}
inline void joint_neutral(const Joint& j, double* q) { std::visit([&](const auto& x) { x.neutral(q); }, j); }
inline void joint_integrate(const Joint& j, const double* q, const double* dq, double* q_out) {
  std::visit([&](const auto& x) { x.integrate(q, dq, q_out); }, j);
}
inline void joint_difference(const Joint& j, const double* q0, const double* q1, double* dq) {
  std::visit([&](const auto& x) { x.difference(q0, q1, dq); }, j);
}
inline void joint_chart_rate(const Joint& j, const double* dq, const double* v, double* dq_dot) {
  std::visit([&](const auto& x) { x.chart_rate(dq, v, dq_dot); }, j);
}

}  // namespace sim::mb
