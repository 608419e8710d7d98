#pragma once
// Test data carried into a Recording for overlay and rating (ISO/TS 18571).
#include <optional>
#include <string>
#include <vector>

namespace sim {

// ISO/TS 18571 sub-scores and overall rating, each in [0, 1].
struct CorrelationRating {
  double corridor = 0.0;   // Z
  double phase = 0.0;      // E_P
  double magnitude = 0.0;  // E_M
  double slope = 0.0;      // E_S
  double overall = 0.0;    // R
  std::string grade;       // "excellent" (R > 0.94), "good" (> 0.8), "fair" (> 0.58), "poor"
};

// One measured channel mapped onto a simulated one.
struct TestOverlay {
  std::string sim_channel;   // Channel::name it is compared with
  std::string test_channel;  // e.g. ISO-MME code "10HEAD0000H3ACRA" or a CSV column
  std::string source;        // file it came from
  std::string unit;          // SI unit of values
  std::vector<double> time;  // s
  std::vector<double> values;
  std::optional<CorrelationRating> rating;
  std::string not_rated;     // why rating is empty when one was tried and cannot be formed (ISO/TS 18571
                             // "not rated" reason); not kept in recording.json
};

}  // namespace sim
