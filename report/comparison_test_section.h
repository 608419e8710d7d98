#pragma once
// The comparison report's test section (`seatsim compare A B --test FILE`): each test channel with
// both runs over it, and the two runs' ratings side by side, so that a design change is judged by
// which run the test supports, not only by how the runs differ from each other.
#include <array>
#include <string>

#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

// Empty (no blocks) when neither run has a test overlaid.
Section comparison_test_section(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                                sim::UnitSystem units);

}  // namespace report
