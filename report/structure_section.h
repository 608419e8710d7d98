#pragma once
// The report's "Structure" section (its verdicts open the report: requirements_table.h): the
// warnings of the model, the margin-of-safety table worst first, the attachment loads, and the seat coloured by its
// worst stress over its yield allowable.
#include <string>
#include <vector>

#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

// Empty title when the run has neither an FE seat nor belt anchors (nothing to show).
Section structure_section(const sim::Recording& rec, sim::UnitSystem units);

// The warnings as paragraphs' text, one per kind (id): the worst in full, then the others by
// where and how far past ("element 20 (3.92×)"), worst first.
std::vector<std::string> grouped_warnings(const std::vector<sim::ModelWarning>& warnings);

// "+0.123" (a margin of safety, two decimals), "∞" for an unloaded member, "—" when not assessed.
std::string margin_text(const std::optional<double>& ms);

}  // namespace report
