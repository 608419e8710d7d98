#pragma once
// The named certification matrix of a rule (docs/studies.md, "Certification matrix"): the tests
// the rule requires, as level indices of three factors the rule adds (test, floor_warp, yaw),
// crossed by design_points with the study's own factors (occupant files, seat places ...).
// For 14 CFR 25.562: Test 1 on a level floor with the deck's yaw, and Test 2 with the floor
// warped on the left or the right and the seat yawed to the left or the right: five tests.
#include <optional>
#include <string>
#include <vector>

#include "sim/study/study_spec.h"

namespace sim::study {

// The rules the matrix knows ("25.562").
bool known_rule(const std::string& rule);

// test (the pulse standard's name), floor_warp (level, left, right), yaw (left, right): the keys
// and values `design` states, with labels for the tables.
std::vector<Factor> rule_factors(const Design& design);

// One entry per required test: the level of each rule factor (nullopt: the deck's own value).
std::vector<std::vector<std::optional<size_t>>> rule_cases(const std::string& rule);

}  // namespace sim::study
