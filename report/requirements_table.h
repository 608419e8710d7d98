#pragma once
// What the report opens with: the run's verdict in one sentence and the table of every
// requirement of its rule (occupant and seat, in the rule's order, then the seat's model checks),
// each with its value, limit, result and why. The same verdicts as summary.json and junit.xml.
#include <vector>

#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

// The verdict sentence, the table, the requirements that do not apply, and the model's warnings.
std::vector<Block> requirements_blocks(const sim::Recording& rec, sim::UnitSystem units);

}  // namespace report
