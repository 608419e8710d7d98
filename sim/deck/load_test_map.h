#pragma once
// A test mapping file (YAML, `channels: [{test: CODE, sim: CHANNEL}, ...]`, the keys of one
// deck test_data entry) -> the mappings with where each was written. For `seatsim report OUT
// --test FILE --map MAPFILE` and `compare`, which overlay a test on a finished run.
#include <filesystem>
#include <vector>

#include "sim/core/test_channel_map.h"

namespace sim {

// Throws sim::InputError (file, line, column, key) when the file cannot be read, is not a
// mapping, has unknown keys or lacks `channels`.
std::vector<TestChannelMap> load_test_map(const std::filesystem::path& path);

}  // namespace sim
