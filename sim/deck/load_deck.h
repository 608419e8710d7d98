#pragma once
// deck file -> DeckSpec: parse the YAML (following !include), validate it against the schema,
// convert to SI, resolve references. Any problem throws sim::InputError naming file, line,
// column and key path; nothing is half-loaded.
#include <filesystem>
#include <vector>

#include "sim/spec/deck_spec.h"

namespace sim {

struct LoadOptions {
  std::filesystem::path data_dir;  // where standard occupants live (data/occupants/); empty: built-in default
  // Confinement (sim/core/input_file.h): files named inside the deck are read only from the
  // deck's folder tree and `allowed` folders. A deck's own `confine: true` confines it too.
  bool confine = false;
  std::vector<std::filesystem::path> allowed;
  // `--set key.path=value` each (sim/deck/overrides.h), validated as the deck is. The deck hash
  // then covers them too (after the files, sorted by key path), so an overridden run is told apart.
  std::vector<std::string> overrides;
};

DeckSpec load_deck(const std::filesystem::path& path, const LoadOptions& options = {});

// The folder of the standard data shipped with seatsim (data/), as built.
std::filesystem::path default_data_dir();

// Names of the standard occupants found in data_dir/occupants, sorted.
std::vector<std::string> standard_occupants(const std::filesystem::path& data_dir);

}  // namespace sim
