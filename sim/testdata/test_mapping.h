#pragma once
// A test file's channels mapped onto a run's channels: checked (both sides exist, the same
// physical quantity) and overlaid. Shared by `check`/`run` (the deck's test_data) and by
// `report OUT --test` (a finished run), so that all of them accept and refuse the same mappings.
#include <span>

#include "sim/core/recording.h"
#include "sim/core/test_channel_map.h"
#include "sim/testdata/test_data.h"

namespace sim {

// Throws InputError at the mapping's key when the test channel is not in `data` (test_at, key
// ".test", listing what the file holds), the simulated channel is not among `rec`'s channels
// (sim_at, ".sim"), or the two are different quantities (sim_at, ".sim": expected and found with
// their units). Units of one dimension agree: both sides are SI by now (g, kN and ms were
// converted when the file was read).
void check_test_mapping(const TestData& data, std::span<const TestChannelMap> map, const Recording& rec);

// check_test_mapping, then one overlay a mapping appended to rec.test_data (unfiltered, on
// rec.time inside the test record, `source` the file's name without its folder). Not rated.
void add_test_overlays(const TestData& data, std::span<const TestChannelMap> map, Recording& rec);

}  // namespace sim
