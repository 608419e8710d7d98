#include "sim/study/point_verdict.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace sim::study {

PointVerdict read_point_verdict(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return {};
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return {};
  PointVerdict v;
  v.verdict = j.value("verdict", "");
  for (const nlohmann::json& e : j.value("verdicts", nlohmann::json::array()))
    if (e.value("pass", nlohmann::json()) == false) {
      const std::string requirement = e.value("requirement", "");
      v.failed.push_back(requirement.empty() ? e.value("id", "") : requirement);
    }
  return v;
}

}  // namespace sim::study
