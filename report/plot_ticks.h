#pragma once
// "Nice" axis ticks: steps of 1, 2, 2.5 or 5 times a power of ten, covering the data range.
#include <string>
#include <vector>

namespace report {

struct Ticks {
  double lo = 0.0;    // axis start (a multiple of step, <= data min)
  double hi = 1.0;    // axis end (a multiple of step, >= data max)
  double step = 0.1;
  std::vector<double> values;        // lo, lo + step, ..., hi
  std::vector<std::string> labels;   // formatted with the decimals the step needs
};

// Ticks for data in [data_min, data_max] with about `target` intervals (at most target + 3).
// An empty or degenerate range is widened around its value.
Ticks nice_ticks(double data_min, double data_max, int target = 6);

// nice_ticks whose range holds every one of `levels` (horizontal lines: limits, reference levels)
// strictly inside, never on the frame: a 60 g limit above a 56 g curve would otherwise fall on the
// top edge and vanish into it. A level on an edge widens the range by half a step on that side
// (at most three times, since a wider range can change the step).
Ticks nice_ticks_holding(double data_min, double data_max, const std::vector<double>& levels, int target = 6);

// The smallest "nice" number >= x: 1, 2, 2.5, 5 times 10^k.
double nice_step_at_least(double x);

}  // namespace report
