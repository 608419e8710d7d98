#include "sim/solver/break_over.h"

namespace sim::solver {

double break_over_angle(double phi, double break_over_moment, const std::function<double(double)>& moment_at,
                        double max_turn, double tolerance) {
  if (!(max_turn > 0.0) || !(moment_at(phi) > break_over_moment)) return phi;
  double lo = phi, hi = phi + max_turn;  // moment_at(lo) > M_b
  if (moment_at(hi) > break_over_moment) return hi;
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (moment_at(mid) > break_over_moment ? lo : hi) = mid;
  }
  return hi;  // the side where the moment is at or below M_b
}

}  // namespace sim::solver
