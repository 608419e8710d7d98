#pragma once
// Fills the metrics of every overlay of a Recording, with the test curve as reference and the
// simulated channel as comparison over the overlay's times: ISO/TS 18571, Sprague–Geers, the
// peaks and the corridor deviation; then judges them (validation_checks.h).
#include "sim/core/recording.h"
#include "sim/testdata/iso18571.h"

namespace sim {

// The simulated curve is compared at the overlay's class (TestOverlay::cfc; as recorded when
// unset) and kept, on the run's time base, as TestOverlay::sim_values for the report to plot.
// An overlay that gives no rating (Iso18571NotRated) keeps rating empty and says why in
// TestOverlay::not_rated; likewise Sprague–Geers (sg_not_rated). Throws std::invalid_argument
// naming an overlay whose sim_channel is not recorded.
void rate_overlays(Recording& recording, const Iso18571Options& options = {});

// The largest |value| of each curve (both on `time`), signed, and when; empty when the test is
// zero everywhere (no relative peak difference then).
std::optional<PeakComparison> compare_peaks(std::span<const double> time, std::span<const double> test,
                                            std::span<const double> sim);

// max |sim − test| / max |test|; empty when the test is zero everywhere.
std::optional<double> corridor_deviation(std::span<const double> test, std::span<const double> sim);

}  // namespace sim
