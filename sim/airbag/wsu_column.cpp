#include "sim/airbag/wsu_column.h"

#include <cmath>

namespace sim::airbag {

ColumnSplit split_torso_movement(const std::function<double(double)>& force_after, double fmax, double tolerance) {
  ColumnSplit s;
  s.force = force_after(1.0);
  if (s.force <= fmax + tolerance) return s;  // the bag alone holds: the column stays
  double lo = 0.0, hi = 1.0;
  const double f0 = force_after(0.0);
  if (f0 >= fmax - tolerance) return {0.0, f0, 0, true};  // at the bound: the column takes all of it
  for (s.iterations = 1; s.iterations <= 100; ++s.iterations) {
    s.alpha = 0.5 * (lo + hi);
    s.force = force_after(s.alpha);
    if (std::abs(s.force - fmax) <= tolerance) return s;
    (s.force > fmax ? hi : lo) = s.alpha;
  }
  s.converged = false;
  return s;
}

}  // namespace sim::airbag
