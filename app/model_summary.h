#pragma once
// The text `seatsim check` prints: what the deck describes, in the deck's own units.
#include <string>

#include "sim/solver/model.h"
#include "sim/spec/deck_spec.h"

namespace app {

std::string model_summary(const sim::DeckSpec& deck);

// What a run of it will cost (sim/solver/run_cost.h), a few lines.
std::string run_cost_summary(const sim::DeckSpec& deck, const sim::solver::Model& model);

}  // namespace app
