#include "sim/study/certification_matrix.h"

namespace sim::study {

namespace {

Factor labelled(std::string name, std::string key, std::vector<std::string> levels, std::vector<std::string> labels) {
  Factor f;
  f.name = std::move(name), f.key = std::move(key), f.levels = std::move(levels), f.labels = std::move(labels);
  return f;
}

}  // namespace

bool known_rule(const std::string& rule) { return rule == "25.562"; }

std::vector<Factor> rule_factors(const Design& d) {
  const FloorWarp& w = d.floor_warp;
  // yaw_right of far25.562-test2 (docs/pulses.md): false yaws the seat to the left.
  return {labelled("test", d.test_key, {"far25.562-test1", "far25.562-test2"}, {"Test 1", "Test 2"}),
          labelled("floor_warp", w.key, {w.level, w.left, w.right}, {"level", "left", "right"}),
          labelled("yaw", d.yaw_key, {"false", "true"}, {"left", "right"})};
}

std::vector<std::vector<std::optional<size_t>>> rule_cases(const std::string& rule) {
  if (!known_rule(rule)) return {};
  // 25.562(b)(1) Test 1 needs no floor deformation and no yaw; (b)(2) Test 2 is yawed 10° either
  // way, with (b)(3)'s floor deformation on either side: the seat must pass every combination.
  std::vector<std::vector<std::optional<size_t>>> cases{{0, 0, std::nullopt}};
  for (size_t warp : {1, 2})
    for (size_t yaw : {0, 1}) cases.push_back({1, warp, yaw});
  return cases;
}

}  // namespace sim::study
