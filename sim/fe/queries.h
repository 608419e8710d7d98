#pragma once
// Read-outs of a converged seat state: node motion, element forces and stresses, support
// reactions (the seat-leg load cells), absorber stroke, and the deformed centre line for drawing.
#include <vector>

#include <Eigen/Dense>

#include "sim/core/snapshot.h"
#include "sim/fe/seat_model.h"

namespace sim::fe {

Eigen::Vector3d node_position(const SeatModel& model, const SeatState& state, int node);  // deformed, W, m
const Eigen::Matrix3d& node_rotation(const SeatState& state, int node);                   // R of the node triad since t0
Eigen::Vector3d node_rotation_vector(const SeatState& state, int node);                   // θ with exp(S(θ)) = R, rad

// End forces of beam e on the element, in the element's current axes: (Fx, Fy, Fz, Mx, My, Mz)
// at end i and end j (N, N·m). Fx at end j is the axial force (tension positive).
const BeamResult& beam_result(const SeatState& state, int beam);

// Reaction of the support on the structure at a node: (F, M) in W (N, N·m); zero on Free DoFs.
Eigen::Matrix<double, 6, 1> support_reaction(const SeatModel& model, const SeatState& state, int node);

double absorber_stroke(const SeatState& state, int absorber);  // m (≥ 0, compressive stroke)
double absorber_force(const SeatState& state, int absorber);   // N, tension positive
// Whether the absorber has bottomed: its committed stroke has reached the law's max_stroke, so it
// no longer strokes and further compression is elastic (absorber.h). Always false without max_stroke.
bool absorber_bottomed(const SeatModel& model, const SeatState& state, int absorber);

// Deformed centre line of beam e as nsegments + 1 points (W, m): the element ends plus the cubic
// Hermite transverse displacements in the co-rotated frame.
std::vector<Eigen::Vector3d> beam_centre_line(const SeatModel& model, const SeatState& state, int beam,
                                              int nsegments = 8);

// What a picture needs of the seat: every beam's centre line (nsegments per element) and every
// absorber's chord, with peak stress and plastic strain, mapped to W by the seat pose (R, p): the
// seat model's frame is the sled frame S when the seat rides a sled.
std::vector<SnapBeam> snapshot_beams(const SeatModel& model, const SeatState& state,
                                     const Eigen::Matrix3d& R_WS = Eigen::Matrix3d::Identity(),
                                     const Eigen::Vector3d& p_WS = Eigen::Vector3d::Zero(), int nsegments = 8);

}  // namespace sim::fe
