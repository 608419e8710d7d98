#pragma once
// The largest run seatsim accepts, checked when the deck is loaded (so `check` refuses what `run`
// would refuse, before any work). Each bound is far above any crash event (CAMI A83-085 records
// 8,001 samples a channel, 161 snapshots and about 3,400 steps) and far below what would exhaust
// the machine or run for days (docs/robustness.md, "Limits").
#include <cstddef>

namespace sim {

inline constexpr double kMaxChannelSamples = 2e6;   // samples of one channel: t_end / channel_interval
inline constexpr double kMaxSnapshots = 2e4;        // snapshots (frames of one view): t_end / print_interval
inline constexpr double kMaxSteps = 1e8;            // integration steps: t_end / dt (fixed) or t_end / dt_max (adaptive, at least)
inline constexpr std::size_t kMaxViews = 32;        // camera views
inline constexpr std::size_t kMaxTitleLength = 10'000;          // characters of the deck title
inline constexpr std::size_t kMaxDescriptionLength = 100'000;   // characters of the deck description

}  // namespace sim
