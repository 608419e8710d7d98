#pragma once
// The study file format as a schema table (sim/deck/schema.h): validated with the deck's own
// machinery (file, line, column, key, expected and found) and exported to docs/study.schema.json
// and docs/study-keys.md by `seatsim schema`.
#include "sim/deck/schema.h"

namespace sim::study {

const deck::Schema& study_schema();

}  // namespace sim::study
