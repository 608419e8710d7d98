#include "tools/validation/blocks.h"

#include <stdexcept>

#include "tools/validation/tables/table_blocks.h"

namespace validation {

const std::vector<Block>& blocks() {
  static const std::vector<Block> all{
      {"cami-sample", cami_sample},         {"cami-integrators", cami_integrators},
      {"cami-variants", cami_variants},     {"cami-structure", cami_structure},
      {"far25-562", far25_562},             {"helicopter-step", helicopter_step},
      {"helicopter-sample", helicopter_sample}, {"far25-561", far25_561},
      {"seat-only-checks", seat_only_checks},
  };
  return all;
}

const Block& block(std::string_view name) {
  std::string names;
  for (const Block& b : blocks()) {
    if (b.name == name) return b;
    names += (names.empty() ? "" : ", ") + b.name;
  }
  throw std::runtime_error("no generated block '" + std::string(name) + "' (there are " + names + ")");
}

}  // namespace validation
