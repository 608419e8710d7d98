#pragma once
// Wall time on the steady clock, for run facts, progress lines and `--timings` (never an output
// that must stay the same from run to run).
#include <chrono>

namespace sim {

// Seconds of steady_clock from `start` to now.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sim
