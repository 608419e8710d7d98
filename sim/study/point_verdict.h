#pragma once
// A finished point's overall verdict and the requirements it failed, from its summary.json: what
// a certification matrix's pass/fail envelope shows for each point.
#include <filesystem>
#include <string>
#include <vector>

namespace sim::study {

struct PointVerdict {
  std::string verdict;              // summary.json "verdict" (pass, fail, ...); empty: no summary
  std::vector<std::string> failed;  // the requirement (else the id) of each verdict with pass false
};

PointVerdict read_point_verdict(const std::filesystem::path& run_dir);

}  // namespace sim::study
