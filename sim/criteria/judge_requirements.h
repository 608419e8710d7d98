#pragma once
// The verdicts of a rule's requirements (regulation.h) on a run whose criteria are evaluated
// (evaluate_criteria.h) and whose seat is judged (structure_verdicts.h):
//
//   (rule, recording.criteria, recording.scene.occupants, recording.verdicts) -> recording.verdicts
//
// in the rule's order, then the seat's checks no requirement names. Per requirement:
//
//   judges a criterion   one verdict per occupant, "<occupant>.<key>": pass or fail against the
//                        limit; "reported" without one; "not assessed" when the occupant's
//                        channels do not give the criterion (the note names the missing role),
//                        or when a criterion the model bounds on the safe side only
//                        (CriterionInfo::pass_only_why: the belts' slide) is past its limit
//   judges the seat      the seat check's verdict (already named "<key>" by judge_structure)
//   not modelled         one "not assessed" verdict per occupant, saying what is missing
//
// A requirement that applies only "where upper torso straps are used" (or a lap belt) gives no
// verdict to an occupant without them; not_applicable() lists those.
#include <string>
#include <vector>

#include "sim/core/recording.h"
#include "sim/criteria/regulation.h"

namespace sim {

void judge_requirements(const Regulation& rule, Recording& recording);

// The paragraphs that apply to an occupant of `recording` through none of their rows, with why:
// "aisle, window: 25.562(c)(1), 25.562(c)(3) (no upper torso strap)", one entry per list of
// occupants; empty when every paragraph applies to everyone.
std::vector<std::string> not_applicable(const Regulation& rule, const Recording& recording);

}  // namespace sim
