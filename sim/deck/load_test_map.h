#pragma once
// A test mapping file (YAML, `channels: [{test: CODE, sim: CHANNEL}, ...]`, the keys of one
// deck test_data entry) -> the mappings with where each was written. For `seatsim report OUT
// --test FILE --map MAPFILE` and `compare`, which overlay a test on a finished run.
#include <filesystem>
#include <vector>

#include "sim/core/decimal_mark.h"
#include "sim/core/test_channel_map.h"

namespace sim {

struct TestMap {
  std::vector<TestChannelMap> channels;
  DecimalMark decimal = DecimalMark::automatic;  // `decimal`: how a CSV test file writes its numbers
};

// Throws sim::InputError (file, line, column, key) when the file cannot be read, is not a
// mapping, has unknown keys or lacks `channels`.
TestMap load_test_map(const std::filesystem::path& path);

}  // namespace sim
