#pragma once
// A cross plot of a test comparison (asked for by `cross_plot: true` on a mapped channel): the
// simulated value against the test's at each time both curves cover, on the run's time base, with
// the line of equality. A model that matches the test lies on the line; a lag shows as a loop, a
// magnitude error as a slope away from it.
#include <optional>

#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

// The figure, or nothing when the overlay was not rated (no simulated curve as compared) or the
// curves share fewer than two times.
std::optional<Figure> cross_plot_figure(const sim::Recording& rec, const sim::TestOverlay& overlay, sim::UnitSystem units);

}  // namespace report
