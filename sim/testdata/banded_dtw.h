#pragma once
// The magnitude part of ISO/TS 18571: dynamic time warping of C against T (equal lengths) with
// the squared difference as cost, steps (1,0), (0,1), (1,1) and a Sakoe-Chiba band of
// ceil(band·N) − 1 cells either side of the diagonal; returns ε_M = Σ|C_w − T_w| / Σ|T_w| along
// the optimal path (0 for two zero curves, +inf for a zero T against a non-zero C).
//
// Where two predecessors cost the same the path takes (i−1, j), then (i, j−1), then the diagonal.
#include <vector>

namespace sim {

double warped_magnitude_error(const std::vector<double>& c, const std::vector<double>& t, double band);

}  // namespace sim
