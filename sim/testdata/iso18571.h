#pragma once
// ISO/TS 18571:2014 objective rating of a comparison curve C (e.g. simulation) against a reference
// curve T (e.g. test), four sub-scores in [0, 1]:
//
//   Z    corridor:  per sample, 1 inside |C − T| < δ_i = a0·max|T|, 0 outside δ_o = b0·max|T|,
//                   ((δ_o − |C − T|)/(δ_o − δ_i))^k_Z between; Z = mean.
//   E_P  phase:     C is shifted against T by n samples, |n| ≤ ε_P·N, to maximise the Pearson
//                   correlation of the overlapping parts (left shift tried first, a tie keeps the
//                   smaller shift); E_P = ((ε_P·N − |n|)/(ε_P·N))^k_P, 1 at n = 0.
//   E_M  magnitude: the shifted, truncated curves are aligned by dynamic time warping (squared
//                   difference cost, steps (1,0), (0,1), (1,1), Sakoe-Chiba band of 10 % of the
//                   length); ε_M = Σ|C_w − T_w| / Σ|T_w|; E_M = ((ε_M,max − ε_M)/ε_M,max)^k_M.
//   E_S  slope:     central-difference derivatives of the shifted curves, smoothed by a 9-point
//                   moving average (1, 3, 5, 7 points towards the ends); ε_S = Σ|C' − T'| / Σ|T'|;
//                   E_S = ((ε_S,max − ε_S)/ε_S,max)^k_S.
//   R = w_Z Z + w_P E_P + w_M E_M + w_S E_S; grade excellent R > 0.94, good > 0.8, fair > 0.58, poor.
//
// Both curves are first resampled (linearly) onto one uniform grid over the interval they share.
// The grid has at most kIso18571MaxPoints points (a longer record is rated on a coarser grid, so
// time and memory stay bounded; docs/test-data.md). Before anything is summed, both curves are
// multiplied by one power of two that brings the larger peak into [0.5, 1): every operation of
// the rating is then exact to the last bit as on the unscaled curves, and no magnitude up to
// DBL_MAX can overflow a sum of squares.
//
// A rating that cannot be formed throws Iso18571NotRated naming why; the result, when returned,
// is always finite.
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "sim/core/correlation.h"

namespace sim {

// Most grid points over the evaluation interval; beyond it the grid step grows to
// interval / (kIso18571MaxPoints − 1). Banded DTW keeps one direction byte per band cell,
// 0.2·n² bytes: 80 MB at this size.
inline constexpr std::size_t kIso18571MaxPoints = 20000;

// The curves give no rating: they share fewer than 10 grid points, the reference is zero
// everywhere, or a sub-score is not a finite number. what() gives the reason. A std::invalid_argument,
// so callers that treat any argument error alike still do.
class Iso18571NotRated : public std::invalid_argument {
 public:
  // what() is "iso18571: <reason>".
  explicit Iso18571NotRated(const std::string& reason)
      : std::invalid_argument("iso18571: " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

struct Iso18571Options {
  double a0 = 0.05;            // inner corridor half-width / max|T|
  double b0 = 0.50;            // outer corridor half-width / max|T|
  double k_corridor = 2.0;     // k_Z
  double k_phase = 1.0;        // k_P
  double k_magnitude = 1.0;    // k_M
  double k_slope = 1.0;        // k_S
  double max_shift = 0.2;      // ε_P,max, fraction of the curve length
  double max_magnitude_error = 0.5;  // ε_M,max
  double max_slope_error = 2.0;      // ε_S,max
  double dtw_band = 0.1;       // Sakoe-Chiba band, fraction of the length
  double w_corridor = 0.4, w_phase = 0.2, w_magnitude = 0.2, w_slope = 0.2;
  std::optional<double> t_start, t_end;   // evaluation interval, s; default: the shared range
  std::optional<double> sample_interval;  // grid step, s; default: the reference's mean step;
                                          // either way no finer than the interval / (kIso18571MaxPoints − 1)
};

// (reference T, comparison C) -> rating. Throws Iso18571NotRated when the curves share fewer than
// 10 grid points, the reference is identically zero or a sub-score is not finite;
// std::invalid_argument when weights do not sum to 1 or a value is not finite.
CorrelationRating iso18571_rating(std::span<const double> reference_time, std::span<const double> reference,
                                  std::span<const double> comparison_time, std::span<const double> comparison,
                                  const Iso18571Options& options = {});

// The same on two curves already on one uniform grid of step dt (no limit on their length).
CorrelationRating iso18571_rating_uniform(std::span<const double> reference, std::span<const double> comparison,
                                          double dt, const Iso18571Options& options = {});

// "excellent", "good", "fair" or "poor" (ISO/TS 18571 Table 2).
std::string iso18571_grade(double overall);

}  // namespace sim
