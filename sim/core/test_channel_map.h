#pragma once
// One measured channel mapped onto a simulated one, with where the mapping was written (a deck's
// test_data[i].channels[k] or a --map file), so that a mapping that does not fit the test file or
// the model is refused at its key.
#include <optional>
#include <string>

#include "sim/core/correlation.h"
#include "sim/core/error.h"

namespace sim {

struct TestChannelMap {
  std::string test;       // ISO-MME channel code or CSV column name
  std::string sim;        // simulated channel name
  std::string key;        // "test_data[0].channels[1]"
  SourceLocation test_at;  // where `test` was written
  SourceLocation sim_at;   // where `sim` was written
  ValidationThresholds thresholds;  // what the channel must meet (the entry's `validation`)
  // The SAE J211 class the mapping names for both curves: 60, 180, 600, 1000; 0: unfiltered.
  // Unset: none named (the test file's own class when it gives one, else unfiltered).
  std::optional<int> cfc;
  bool cross_plot = false;  // the report adds a cross plot (simulation against test) of the channel
};

}  // namespace sim
