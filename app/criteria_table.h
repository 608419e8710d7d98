#pragma once
// The criteria of `seatsim criteria` as a text table, in the report's display units: g, kN or
// lbf, N·m or lbf·in, mm or in, times in ms (report/display_units.h), so that the console and
// the report show the same numbers.
#include <string>
#include <vector>

#include "sim/core/criterion.h"
#include "sim/core/units.h"

namespace app {

std::string format_criteria_table(const std::vector<sim::CriterionResult>& results, sim::UnitSystem units);

// The occupant as a reader knows it: a run's name ("center") as it is; the two leading digits of
// an ISO/TS 13499 channel code ("11") as "11 (test object 1, position 1)".
std::string occupant_label(const std::string& occupant);

}  // namespace app
