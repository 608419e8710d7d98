#pragma once
// `--test FILE [--map MAPFILE]` of `report` and `compare`: a test overlaid on a finished run
// without solving again.
#include <string>

#include "sim/core/recording.h"

namespace app {

// Replaces every test overlay of `rec` by those of test file `file`, mapped by `map_file` (a test
// mapping file, sim/deck/load_test_map.h) or, when it is empty, by the mapping of the overlays the
// run already has (the same test channels onto the same simulated channels, e.g. a corrected test
// file). Checked as `check` checks a deck's test_data and rated as `run` rates it. Throws
// sim::InputError (exit 2) for a file that does not parse, a mapping that does not fit, or no
// mapping at all (no --map and a run without overlays).
void replace_test_overlays(sim::Recording& rec, const std::string& file, const std::string& map_file);

}  // namespace app
