#include "sim/testdata/overlay_rating.h"

#include <stdexcept>

namespace sim {

void rate_overlays(Recording& recording, const Iso18571Options& options) {
  for (TestOverlay& o : recording.test_data) {
    const Channel* c = recording.find(o.sim_channel);
    if (!c) throw std::invalid_argument("rate_overlays: test overlay '" + o.test_channel +
                                        "' names channel '" + o.sim_channel + "', which is not recorded");
    o.rating.reset();
    o.not_rated.clear();
    if (o.time.size() < 2) {
      o.not_rated = "the test record overlaps the simulation at fewer than 2 times";
      continue;
    }
    try {
      o.rating = iso18571_rating(o.time, o.values, recording.time, c->values, options);
    } catch (const Iso18571NotRated& e) {
      o.not_rated = e.reason();
    }
  }
}

}  // namespace sim
