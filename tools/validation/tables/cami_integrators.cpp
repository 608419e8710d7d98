// docs/validation.md §1.2, integrator and step: the sample's bs3 (rtol 1e-4) and the dopri5
// (rtol 1e-6) it replaced, both at the 0.1 ms step cap, against dopri5 at half the cap, the
// converged reference.
#include "tools/validation/markdown_table.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

FigureText cami_integrators(DeckRuns& runs) {
  MarkdownTable table({"run", "steps", "EA strokes 21 / 24", "lap-belt peaks", "lumbar loads"});
  const struct {
    const char* label;
    const char* deck;
    Tolerance steps;
  } rows[] = {{"bs3, rtol 1e-4, dt_max 0.1 ms (the sample)", cami::kSample, kSteps},
              {"dopri5, rtol 1e-6, dt_max 0.1 ms", "validation/cami-a83-085-dopri5.yaml", kStepsBelowCap},
              {"dopri5, rtol 1e-6, dt_max 0.05 ms (reference)", "validation/cami-a83-085-dopri5-half-step.yaml", kStepsBelowCap}};
  for (const auto& r : rows) {
    const sim::Recording& run = runs.recording(r.deck);
    table.row({r.label, FigureText().number(static_cast<double>(run.facts.steps), 0, r.steps), cami::ea_strokes(run),
               cami::lap_belt_peaks(run), cami::lumbar_loads(run)});
  }
  return table.text();
}

}  // namespace validation
