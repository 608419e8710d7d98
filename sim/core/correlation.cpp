#include "sim/core/correlation.h"

#include <cmath>

namespace sim {

double PeakComparison::difference() const { return (sim - test) / std::abs(test); }

std::string validation_verdict(const std::vector<TestOverlay>& overlays) {
  bool any_pass = false, any_incomplete = false;
  for (const TestOverlay& o : overlays) {
    if (o.verdict == "fail") return "fail";
    any_incomplete = any_incomplete || o.verdict == "incomplete";
    any_pass = any_pass || o.verdict == "pass";
  }
  return any_incomplete ? "incomplete" : any_pass ? "pass" : "reported";
}

}  // namespace sim
