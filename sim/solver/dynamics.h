#pragma once
#include <optional>
// One evaluation of the occupants' equations of motion, in named stages:
//
//   fwd_position      tree kinematics, sled pose, surfaces and ellipsoids in W, contact geometry
//   fwd_force         joint resistance, contact laws, belts  -> qfrc_joint, f_ext_W
//   fwd_acceleration  ABA                                    -> qdd
//
// (t, q, v) -> qdd, leaving every intermediate in the State for recording. Pure with respect to
// the history (it reads, never writes, the committed states; the belts' warm start is the one
// exception, and it changes only how fast the path converges, not where).
#include "sim/solver/state.h"

namespace sim::solver {

// How the sled moves: the crash pulse, or held still at its t = 0 pose (initial seating).
enum class SledMode { Pulse, Frozen };

void evaluate(const Model& m, State& s, double t, const mb::VecX& q, const mb::VecX& v, SledMode mode = SledMode::Pulse);

// A dynamic seat (coupling: dynamic) at rest in equilibrium at the start of the crash, under the
// occupants' loads in their current pose and motion and its own weight and d'Alembert load (the
// quasi-static solve), so that its masses do not start out of balance. No-op without a seat.
void equilibrate_seat(const Model& m, State& s);

// Accepts the state in s.mb after a step of length dt: commits the history of joints, contacts
// and belts, integrates the external work, and checks for divergence (throws DivergenceError).
// work: the external work over the step by the integrator's own quadrature (MbState::integral of
// s.power); without it, the trapezoid of the power at the two step ends. On return the workspace
// (s.data, s.qdd, the contact and belt results...) is the evaluation at s.mb with the committed
// history: what evaluate(m, s, s.mb.t, s.mb.q, s.mb.v, mode) would compute.
void accept_step(const Model& m, State& s, double dt, SledMode mode = SledMode::Pulse,
                 std::optional<double> work = std::nullopt);

// accept_step for a workspace that already holds the evaluation at s.mb with the history as it
// stands (the integrator's last stage was at the accepted state, and nothing has been evaluated
// since): the same result without evaluating again.
void accept_evaluated_step(const Model& m, State& s, double dt, SledMode mode = SledMode::Pulse,
                           std::optional<double> work = std::nullopt);

// Initial state: configuration, histories, zero-load belt lengths and energy reference.
State initial_state(const Model& m);

// The pose in W of the frame an attachment names: the sled frame S, or W itself for the ground.
struct FramePose {
  Eigen::Matrix3d R_WF;
  Eigen::Vector3d p_WF;
  Eigen::Vector3d point_W(const Eigen::Vector3d& p_F) const { return p_WF + R_WF * p_F; }
};
FramePose attachment_pose(const State& s, Attachment a);

// Fits the belts to the occupant where it now sits: zero-load lengths from the current pose
// (SOM-TA 4.2), then re-evaluates.
void fit_belts(const Model& m, State& s);

// Makes the current state the energy reference (E0 = its energy, no external work yet).
void reset_energy_reference(const Model& m, State& s);

// Kinetic + gravity potential of all occupants (needs evaluate or forward_kinematics).
double mechanical_energy(const Model& m, const State& s);

}  // namespace sim::solver
