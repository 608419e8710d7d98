#pragma once
// The responses of one finished point, read from its ordinary outputs (summary.json, channels/):
// each a number (or true/false, or a text for a verdict's status) as JSON, null when the outputs
// do not hold it (the reason goes to `missing`).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/study/study_spec.h"

namespace sim::study {

struct PointResponses {
  std::vector<nlohmann::json> values;  // one per response, in the study's order
  std::vector<std::string> missing;    // "name: why", for those that are null
  std::vector<std::string> units;      // one per response: the channel's or summary entry's unit ("" unknown)
};

PointResponses read_responses(const std::filesystem::path& run_dir, const std::vector<Response>& responses);

// A channel reduced: max, min, peak (the sample of largest magnitude, with its sign), final.
double reduce_channel(const std::vector<double>& values, const std::string& measure);

}  // namespace sim::study
