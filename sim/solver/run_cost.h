#pragma once
// What a run of a model will cost, estimated before it starts, for `seatsim check`: steps,
// samples, snapshots, frames and the size of what it writes. The limits themselves are checked
// when the deck is loaded (sim/spec/run_limits.h); this says how far below them a deck is.
#include "sim/solver/model.h"

namespace sim::solver {

struct RunCost {
  double steps = 0.0;          // integration steps (at least this many for an adaptive integrator)
  bool steps_lower_bound = false;
  long channels = 0;           // channels recorded
  long samples = 0;            // samples of each channel
  long snapshots = 0;          // snapshots (one frame of each view each)
  long frames = 0;             // frames of all views (0 when frames are off)
  double channel_bytes = 0.0;  // channels/*.csv, about
  double frame_bytes = 0.0;    // frames/*/*.png, about
};

RunCost estimate_run_cost(const Model& m);

}  // namespace sim::solver
