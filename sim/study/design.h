#pragma once
// The designs of a study (docs/studies.md): the generators, each a pure function of the factor
// count, levels and seed, and the study's points as the `--set` values each point runs with.
#include <optional>
#include <string>
#include <vector>

#include "sim/study/seeded_random.h"
#include "sim/study/study_spec.h"

namespace sim::study {

// Every combination of level indices, the last factor varying fastest.
std::vector<std::vector<size_t>> full_factorial(const std::vector<size_t>& level_counts);
// The base (every factor as the deck has it: nullopt), then each factor's levels in turn.
std::vector<std::vector<std::optional<size_t>>> one_at_a_time(const std::vector<size_t>& level_counts);
// `points` points in [0, 1)^factors, each factor's values one in each of `points` equal strata.
std::vector<std::vector<double>> latin_hypercube(size_t factors, size_t points, SeededRandom& random);
// Face-centred central composite in coded units (-1, 0, 1): the 2^k corners (full-factorial
// order), the 2k axial points (factor by factor, -1 then +1) and the centre.
std::vector<std::vector<double>> central_composite(size_t factors);
// `points` draws, point by point, factor by factor.
std::vector<std::vector<double>> monte_carlo(const std::vector<Distribution>& distributions, size_t points,
                                             SeededRandom& random);

// One point of a study: per factor the value given to `--set` (nullopt: the deck's own) and, when
// it is a number (or a number with a unit), that number for statistics and fits, and the label
// the tables show (the factor's label of the level, else the value; "" for the deck's own).
struct Point {
  std::vector<std::optional<std::string>> values;
  std::vector<std::optional<double>> numbers;
  std::vector<std::string> labels;
};

std::vector<Point> design_points(const StudySpec& study);

// The shortest text that reads back as the same double ("0.1", "2.1e+11").
std::string format_number(double x);

}  // namespace sim::study
