#pragma once
// Whether a committed generated table is still what the generator gives. Line by line, the
// committed text is read as the regenerated one is built: its literal text must be the same, and
// each of its numbers must be printed to the same decimals and lie within the figure's tolerance
// of the regenerated value. Rounding is allowed for: a number printed to d decimals may differ
// from the unrounded value by a further half unit of its last digit, so an exact figure must
// print the same.
#include <string>
#include <string_view>
#include <vector>

#include "tools/validation/figure_text.h"

namespace validation {

struct StaleFigure {
  size_t line = 0;        // 1-based, within the compared text
  std::string committed;  // that line as committed ("" past the end)
  std::string generated;  // that line as regenerated ("" past the end)
  std::string why;        // what differs, with the numbers and the tolerance
};

// Every line of `committed` that is stale against `generated`; empty when the table is current.
std::vector<StaleFigure> stale_figures(std::string_view committed, const FigureText& generated);

}  // namespace validation
