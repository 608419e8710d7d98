#pragma once
// The test comparison in summary.json and junit.xml: every overlay with its ISO/TS 18571 rating
// (and how it was formed), Sprague–Geers errors, peaks, corridor deviation, thresholds, checks and
// verdict; one JUnit case per check.
#include <nlohmann/json.hpp>
#include <string>

#include "sim/core/correlation.h"

namespace report {

nlohmann::ordered_json overlay_json(const sim::TestOverlay& o);

// "SG M = 0.312 (limit |SG M| ≤ 0.400)", "R = 0.712 (limit R > 0.800)", "peak time = 2.10 ms ...".
std::string check_message(const sim::ValidationCheck& c);

}  // namespace report
