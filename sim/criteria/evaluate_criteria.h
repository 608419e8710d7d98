#pragma once
// Evaluates every criterion the mapped channels allow, for one regulation, and attaches that
// regulation's limits: a criterion a requirement of the regulation judges gets its limit (none:
// reported only) and citation (regulation.h). docs/criteria.md lists what each region yields:
//
//   head accel (x, y, z or resultant)   hic, hic15, hic36, head_si, head_peak
//   chest accel                         chest_a3ms, chest_si
//   pelvis accel z                      pelvis_accel_z (peak upward, CFC 60)
//   seat-pan accel z                    dri, seat_pan_accel_z (peak upward)
//   lumbar force z                      lumbar_load (peak compression), lumbar_tension
//   femur force z                       femur_left, femur_right (peak compression)
//   upper neck Fx, Fz, My               neck_tension, neck_compression, neck_flexion, neck_extension,
//                                       nij_nte, nij_ntf, nij_nce, nij_ncf, nij
//   upper torso strap force             upper_torso_strap (one strap) or upper_torso_strap_<inst>
//                                       and upper_torso_strap_total (two or more)
//   lap belt force                      lap_belt[_<inst>]
//   seat-leg forces                     seat_leg[_<inst>] (peak resultant of the mapped axes)
//
// Channels are CFC-filtered per role (uniform time step required unless every role is
// `filtered`); resultants are formed after filtering the components. A filtered resultant that
// dips below zero is clipped at zero before HIC, SI and the clip.
#include <span>
#include <vector>

#include "sim/core/recording.h"
#include "sim/criteria/criteria_mapping.h"
#include "sim/criteria/regulation.h"

namespace sim {

// (time, channels, mapping, regulation) -> results, in the order of the table above, per occupant
// in order of first appearance. Throws std::invalid_argument naming a mapped channel that is
// missing or whose length differs from time.
std::vector<CriterionResult> evaluate_criteria(std::span<const double> time, const std::vector<Channel>& channels,
                                               const CriteriaMapping& mapping, const Regulation& regulation);

// Replaces recording.criteria with evaluate_criteria(recording.time, recording.channels, ...).
void evaluate_criteria(Recording& recording, const CriteriaMapping& mapping, const Regulation& regulation);

}  // namespace sim
