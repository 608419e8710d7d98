#pragma once
// Linear resampling of a sampled curve onto other times (test data onto a run's time base, two
// curves onto one grid).
#include <span>
#include <vector>

namespace sim {

// (t, x) sampled, grid -> x at the grid times (linear; a grid time outside [t_front, t_back]
// takes the end value). t non-decreasing (a repeated time is a jump: the later value is used
// from it on). Throws std::invalid_argument for mismatched sizes or an empty record.
std::vector<double> resample_linear(std::span<const double> time, std::span<const double> values,
                                    std::span<const double> grid);

}  // namespace sim
