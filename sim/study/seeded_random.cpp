#include "sim/study/seeded_random.h"

#include <cmath>
#include <numbers>

namespace sim::study {

double SeededRandom::normal() {
  const double u1 = 1.0 - uniform();  // in (0, 1]: the logarithm is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace sim::study
