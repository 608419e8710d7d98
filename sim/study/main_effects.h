#pragma once
// How much each factor moves a response. For designs of levels: the main effect of each level,
// the mean response of the points at that level minus the grand mean, and the factor's
// sensitivity, the range of its level means. For continuous designs (latin hypercube, central
// composite, Monte Carlo): the standardised regression coefficient b_j·sd(x_j)/sd(y) of a linear
// least-squares fit, and its square as the sensitivity (the share of variance it explains when
// the factors are independent).
#include <optional>
#include <string>
#include <vector>

namespace sim::study {

struct LevelEffect {
  std::vector<std::string> levels;  // in order of first appearance
  std::vector<double> effects;      // mean at the level minus the grand mean
  double sensitivity = 0.0;         // max − min of the level means
};

// labels[i][j]: point i's label of factor j; y[i]: its response (nullopt: not a number, left out).
std::vector<LevelEffect> level_effects(const std::vector<std::vector<std::string>>& labels,
                                       const std::vector<std::optional<double>>& y);

// x: one row per point, one value per factor. nullopt when there are no more points than factors
// or the response or a factor does not vary.
std::optional<std::vector<double>> standardised_coefficients(const std::vector<std::vector<double>>& x,
                                                             const std::vector<double>& y);

}  // namespace sim::study
