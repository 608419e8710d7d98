#include "sim/testdata/overlay_rating.h"

#include <cmath>
#include <stdexcept>

#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/overlay.h"
#include "sim/testdata/sprague_geers.h"
#include "sim/testdata/validation_checks.h"

namespace sim {
namespace {

size_t largest_magnitude(std::span<const double> v) {
  size_t k = 0;
  for (size_t i = 1; i < v.size(); ++i)
    if (std::abs(v[i]) > std::abs(v[k])) k = i;
  return k;
}

void rate_iso18571(TestOverlay& o, std::span<const double> time, std::span<const double> sim, const Iso18571Options& options) {
  try {
    o.rating = iso18571_rating(o.time, o.values, time, sim, options);
  } catch (const Iso18571NotRated& e) {
    o.not_rated = e.reason();
  }
}

void rate_sprague_geers(TestOverlay& o, std::span<const double> sim) {
  try {
    o.sprague_geers = sprague_geers(o.time, o.values, sim);
  } catch (const std::invalid_argument& e) {
    o.sg_not_rated = e.what();
  }
}

// The simulated channel as it is compared with overlay `o`: filtered at the overlay's class on the
// run's time base, or as recorded when the comparison is unfiltered.
std::vector<double> compared_values(const Recording& rec, const Channel& c, const TestOverlay& o) {
  if (!o.cfc) return c.values;
  return cfc_filter(c.values, uniform_sample_interval(rec.time), cfc_from_class(*o.cfc));
}

}  // namespace

std::optional<PeakComparison> compare_peaks(std::span<const double> time, std::span<const double> test,
                                            std::span<const double> sim) {
  if (time.empty()) return std::nullopt;
  const size_t kt = largest_magnitude(test), ks = largest_magnitude(sim);
  if (test[kt] == 0.0) return std::nullopt;
  return PeakComparison{test[kt], time[kt], sim[ks], time[ks]};
}

std::optional<double> corridor_deviation(std::span<const double> test, std::span<const double> sim) {
  if (test.empty()) return std::nullopt;
  const double peak = std::abs(test[largest_magnitude(test)]);
  if (peak == 0.0) return std::nullopt;
  double worst = 0.0;
  for (size_t i = 0; i < test.size(); ++i) worst = std::max(worst, std::abs(sim[i] - test[i]));
  return worst / peak;
}

void rate_overlays(Recording& recording, const Iso18571Options& options) {
  for (TestOverlay& o : recording.test_data) {
    const Channel* c = recording.find(o.sim_channel);
    if (!c) throw std::invalid_argument("rate_overlays: test overlay '" + o.test_channel +
                                        "' names channel '" + o.sim_channel + "', which is not recorded");
    o.rating.reset();
    o.sim_values.clear();
    o.sprague_geers.reset();
    o.peak.reset();
    o.corridor_deviation.reset();
    o.not_rated.clear();
    o.sg_not_rated.clear();
    if (o.time.size() < 2) {
      o.not_rated = o.sg_not_rated = "the test record overlaps the simulation at fewer than 2 times";
    } else {
      const std::vector<double> sim_full = compared_values(recording, *c, o);
      rate_iso18571(o, recording.time, sim_full, options);
      // The overlay's times are grid times of the run, so this picks the channel's own samples.
      const std::vector<double> sim = resample_linear(recording.time, sim_full, o.time);
      o.sim_values = sim_full;
      rate_sprague_geers(o, sim);
      o.peak = compare_peaks(o.time, o.values, sim);
      o.corridor_deviation = corridor_deviation(o.values, sim);
    }
    judge_overlay(o);
  }
}

}  // namespace sim
