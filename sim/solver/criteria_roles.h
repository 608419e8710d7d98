#pragma once
// Which channel of a run is which for the injury criteria: the model's accelerometers named
// head / chest / pelvis, its load cells named lumbar / neck / femur_left / femur_right, and the
// belts' straps. The channels are in SAE J211 signs already (recorder.h).
#include "sim/criteria/criteria_mapping.h"
#include "sim/solver/model.h"

namespace sim::solver {

CriteriaMapping criteria_mapping(const Model& m);

// Test data named in the deck, read, mapped onto simulated channels, resampled and filtered on
// the Recording's time grid, and rated by ISO/TS 18571. Throws InputError for a bad file or an
// unknown channel.
void add_test_data(const std::vector<TestDataSpec>& specs, const std::string& deck_file, Recording& rec);

// The same files read and the same channels checked, against the channels that model `m` will
// record, before any solve (build_model calls it, so `check` refuses what `run` would).
void check_test_data(const std::vector<TestDataSpec>& specs, const std::string& deck_file, const Model& m);

}  // namespace sim::solver
