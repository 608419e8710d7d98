#include "app/test_overlay.h"

#include "sim/core/error.h"
#include "sim/deck/load_test_map.h"
#include "sim/testdata/overlay_rating.h"
#include "sim/testdata/test_data.h"
#include "sim/testdata/test_mapping.h"

namespace app {
namespace {

// The mapping and thresholds of the overlays a run has, located at the --test argument (they were checked when
// the run was made; a new file must hold the same test channels).
std::vector<sim::TestChannelMap> mapping_of(const sim::Recording& rec, const std::string& file) {
  std::vector<sim::TestChannelMap> map;
  for (size_t i = 0; i < rec.test_data.size(); ++i) {
    const sim::TestOverlay& o = rec.test_data[i];
    // The class the run's mapping named, if it named one.
    const std::optional<int> cfc = o.cfc_source == "deck" ? std::optional<int>(o.cfc.value_or(0)) : std::nullopt;
    map.push_back({o.test_channel, o.sim_channel, "--test (the run's test channel " + std::to_string(i) + ")", {file}, {file},
                   o.thresholds, cfc, o.cross_plot});
  }
  if (map.empty())
    throw sim::InputError({file}, "--map", "expected a mapping file: the run has no test overlay whose mapping could be reused");
  return map;
}

}  // namespace

void replace_test_overlays(sim::Recording& rec, const std::string& file, const std::string& map_file) {
  const sim::TestMap map = map_file.empty() ? sim::TestMap{mapping_of(rec, file)} : sim::load_test_map(map_file);
  const sim::TestData data = sim::read_test_data(file, map.decimal);
  rec.test_data.clear();
  sim::add_test_overlays(data, map.channels, rec);
  sim::rate_overlays(rec);
}

}  // namespace app
