#pragma once
// Fills TestOverlay::rating for every overlay of a Recording: ISO/TS 18571 with the test curve
// as reference and the simulated channel as comparison, over the overlay's time range.
#include "sim/core/recording.h"
#include "sim/testdata/iso18571.h"

namespace sim {

// An overlay that gives no rating (Iso18571NotRated) keeps rating empty and says why in
// TestOverlay::not_rated. Throws std::invalid_argument naming an overlay whose sim_channel is not
// recorded.
void rate_overlays(Recording& recording, const Iso18571Options& options = {});

}  // namespace sim
