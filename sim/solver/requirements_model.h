#pragma once
// The rule a run is judged by: the deck's regulation (sim/criteria/regulation.h) with the deck's
// own requirements (criteria.requirements) applied:
//
//   paragraph of the deck's rule     its rows take the entry's limit, title and source
//   paragraph of another rule        its rows are added, keyed "<rule>/<key>"
//   criterion                        a new requirement, keyed by its id
//
// A requirement the deck wrote must be one the occupants' channels can give: a criterion whose
// channel role (criterion_catalogue.h) an occupant lacks is an input error at the entry, not a
// verdict left open (the rule's own paragraphs are "not assessed" instead: the deck did not ask).
#include "sim/criteria/criteria_mapping.h"
#include "sim/criteria/regulation.h"
#include "sim/solver/model.h"

namespace sim::solver {

// Throws InputError at the entry (file, line, column, key) for a duplicate key or a role an
// occupant does not have.
Regulation deck_rule(const DeckSpec& deck, const Model& m, const CriteriaMapping& mapping);

}  // namespace sim::solver
