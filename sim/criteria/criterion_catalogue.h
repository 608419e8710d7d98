#pragma once
// Every criterion evaluate_criteria can compute, by id: the channel role it reads (body and kind
// of measurement), its unit and the quantity a deck writes its limit in. The requirement tables
// (regulation.h) and the deck's own requirements name criteria by these ids; a requirement is
// only as good as the occupant's channels, so this is also what says which role a missing
// criterion lacked.
//
// Criteria with an instance suffix (lap_belt_<inst>, seat_leg_<inst>, upper_torso_strap_<inst>)
// are reported only and are not listed: no requirement names them.
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/units.h"
#include "sim/criteria/criteria_mapping.h"

namespace sim {

struct CriterionInfo {
  std::string_view id;            // "lumbar_load"
  std::string_view what;          // "peak compression of the lumbar load cell"
  Body body;                      // the role it reads
  std::vector<Kind> kinds;        // the kinds of that body's channels it needs (Nij: force and moment)
  std::string_view unit;          // "N", "N*m", "m/s^2", "1"
  Quantity quantity;              // what a deck's limit is written as
  bool higher_is_worse = true;    // a limit on it is a maximum
  bool seat = false;              // a seat criterion (no occupant): seat legs
  // Non-empty: the model's value bounds the real one on the safe side only, so a value past the
  // limit is not assessed, for this reason (the belts slide over frictionless bodies).
  std::string_view pass_only_why = {};
};

const std::vector<CriterionInfo>& criterion_catalogue();

// nullptr for an id that is not in the catalogue.
const CriterionInfo* find_criterion(std::string_view id);

// "upper neck load cell moment", "seat-pan accelerometer": the role a criterion reads, in words.
std::string role_text(const CriterionInfo& info);

}  // namespace sim
