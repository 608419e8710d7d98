#pragma once
// study file -> StudySpec: parsed and validated as a deck is (sim/deck/value.h), then checked for
// what the schema cannot say (each factor has what its design needs). Throws sim::InputError
// naming file, line, column and key.
#include <filesystem>

#include "sim/study/study_spec.h"

namespace sim::study {

StudySpec load_study(const std::filesystem::path& path);

}  // namespace sim::study
