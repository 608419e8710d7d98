#pragma once
// What the study report's sections share: each point's value of a response, and the axis and
// column names of factors and responses with their units.
#include <optional>
#include <string>
#include <vector>

#include "study_report/study_report.h"

namespace study_report {

// Response r of each point: its number, or nullopt (a failed point, a missing or non-numeric value).
std::vector<std::optional<double>> response_values(const StudyResults& results, size_t r);

// "tip [m]": the response's name and unit (the study's, else the first point that had one).
std::string response_axis(const StudyResults& results, size_t r);

// Whether every point has a number for factor j (a modulus, a place), as opposed to labels
// (occupant files, Test 1 / Test 2, left / right).
bool numeric_factor(const StudyResults& results, size_t j);

// "E [GPa]" for a numeric factor; for labels, what the level numbers on the axis stand for.
std::string factor_axis(const StudyResults& results, size_t j);

// Factor j of each point on an axis: its number, or for labels the level's number (1, 2, ...).
std::vector<double> factor_coordinates(const StudyResults& results, size_t j);

// The points where response r is a number: each one's factor coordinates (factor_coordinates)
// and its value, for fits.
struct Samples {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
};
Samples numeric_samples(const StudyResults& results, size_t r);

// The distinct labels of factor j in order of first appearance.
std::vector<std::string> factor_levels(const StudyResults& results, size_t j);

// A value with four significant digits ("0.001234", "1.5e+05").
std::string number_text(double x);

// Whether the design places points on levels (main effects by level) rather than in ranges.
bool level_design(const sim::study::StudySpec& spec);

}  // namespace study_report
