#pragma once
// A time-history figure as the interactive report's plot script reads it (templates/interactive/
// plots.js): title, axis labels, and per curve label, colour, dash, role and samples, the values
// as the static plot draws them (display units), on a grid of 1e-4 of the axis span.
#include <nlohmann/json.hpp>
#include <optional>

#include "report/plot_figure.h"

namespace report {

// Only figures over time ("Time [ms]" or "Time [s]") are interactive; others give nullopt.
std::optional<nlohmann::json> plot_json(const Figure& f);

}  // namespace report
