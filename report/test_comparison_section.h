#pragma once
// The report's test comparison: where the test came from (file, SHA-256, how each rating was
// formed), the ISO/TS 18571 ratings, and the validation table (Sprague–Geers, peaks, corridor,
// the checks against the thresholds and a verdict per channel and for the run).
#include <string>

#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

Section test_comparison_section(const sim::Recording& rec, sim::UnitSystem units);

// The cell style of an ISO/TS 18571 grade (poor: fail, good or excellent: pass) and of a
// channel's validation verdict (fail, pass, else a note), for every table that shows them.
Style grade_style(const std::string& grade);
Style verdict_style(const std::string& verdict);

// The summary's sentence: "3 test channels are compared (ISO/TS 18571, Sprague–Geers): validation
// verdict FAIL (1 of 3 channels failed)." or that there was no test.
std::string test_comparison_summary(const sim::Recording& rec);

}  // namespace report
