#pragma once
// Assembly of the seat's internal forces and tangent, and commit of a converged state.
#include "sim/fe/seat_model.h"

namespace sim::fe {

// (configuration, committed history) -> state.ws.f_int (and state.ws.K when want_tangent), with
// the trial element states in state.ws. Throws std::domain_error if an element degenerates.
void assemble(const SeatModel& model, SeatState& state, bool want_tangent);

// assemble() with every element's tangent at its elastic stiffness: beams with their virgin
// sections (no plasticity, no local buckling), absorbers at the law's slope k (stroking, bottomed,
// slack or not). A plastic section or a stroking absorber unloads along that slope at any step, so
// it is what bounds an explicit step's stability; the geometric terms are the current ones.
void assemble_elastic_tangent(const SeatModel& model, SeatState& state);

// Trial element states of the last assemble() -> committed history; fills beam_result and
// absorber_force, then applies local buckling (eq. 77) to the committed radial scales and the
// rupture laws (rupture.h): a beam reaching its law opens, recorded in state.ruptures at `time`.
void commit(const SeatModel& model, SeatState& state, double time);

// Current position of the end of beam e at its node `end` (0: i, 1: j), offsets included.
Eigen::Vector3d beam_end_position(const SeatModel& model, const SeatState& state, int e, int end);

// Applies a vector of DoF increments (6·nnode; translations added, spins compounded).
void apply_increment(const SeatModel& model, SeatState& state, const Eigen::VectorXd& delta);

}  // namespace sim::fe
