#pragma once
// Test data onto a simulation's time grid: filtered like the simulated channel (same CFC, at the
// test's own sample rate, before resampling), then linearly interpolated at the grid times that
// lie inside the test record.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/core/correlation.h"
#include "sim/core/resample_linear.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/test_data.h"

namespace sim {


// Onto a uniform grid t_0 + k·Δt covering [t_0, t_end] (the last point at or before t_end).
std::vector<double> uniform_grid(double t_start, double t_end, double sample_interval);

// signal -> overlay for `sim_channel`: filtered at `cfc` (when set; a signal already recorded at
// that class or a lower one is not filtered again), resampled at the grid times inside the
// signal's time range. Throws std::invalid_argument when the signal cannot be filtered (non-uniform).
TestOverlay make_overlay(const TestSignal& signal, const std::string& sim_channel, std::span<const double> grid,
                         std::optional<Cfc> cfc);

// The signal filtered at `cfc` (same rule as make_overlay) on its own time base.
std::vector<double> filtered_values(const TestSignal& signal, Cfc cfc);

}  // namespace sim
