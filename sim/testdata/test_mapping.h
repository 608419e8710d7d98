#pragma once
// A test file's channels mapped onto a run's channels: checked (both sides exist, the same
// physical quantity) and overlaid. Shared by `check`/`run` (the deck's test_data) and by
// `report OUT --test` (a finished run), so that all of them accept and refuse the same mappings.
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "sim/core/recording.h"
#include "sim/core/test_channel_map.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/test_data.h"

namespace sim {

// Throws InputError at the mapping's key when the test channel is not in `data` (test_at, key
// ".test", listing what the file holds), the simulated channel is not among `rec`'s channels
// (sim_at, ".sim"), or the two are different quantities (sim_at, ".sim": expected and found with
// their units). Units of one dimension agree: both sides are SI by now (g, kN and ms were
// converted when the file was read).
void check_test_mapping(const TestData& data, std::span<const TestChannelMap> map, const Recording& rec);

// The class a comparison filters both curves at, and who named it: the mapping's (0: unfiltered)
// as "deck", else the test channel's own J211 class as "test file", else none ("none named").
// Never the other curve's class: a test is not filtered at whatever the simulation channel uses.
std::pair<std::optional<Cfc>, std::string> comparison_class(const TestChannelMap& m, const TestSignal& signal);

// check_test_mapping, then one overlay a mapping appended to rec.test_data (the test filtered at
// comparison_class, on rec.time inside the test record, `source` the file's name without its
// folder). Not rated: rate_overlays filters the simulated curve at the same class.
void add_test_overlays(const TestData& data, std::span<const TestChannelMap> map, Recording& rec);

}  // namespace sim
