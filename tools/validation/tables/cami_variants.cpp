// docs/validation.md §1.2, the seat's mass and the occupant model: the sample (SOM-TA's massless
// quasi-static seat, 3-D occupants) beside the dynamic seat at its step cap and at half of it,
// and beside SOM-TA's own 2-D occupant (samples/cami-a83-085/deck-2d.yaml).
#include "tools/validation/markdown_table.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"

namespace validation {

FigureText cami_variants(DeckRuns& runs) {
  const char* decks[] = {cami::kSample, "validation/cami-a83-085-dynamic.yaml", "validation/cami-a83-085-dynamic-half-step.yaml",
                         "samples/cami-a83-085/deck-2d.yaml"};
  const auto row = [&](const char* label, FigureText (*figure)(const sim::Recording&)) {
    std::vector<FigureText> cells{label};
    for (const char* deck : decks) cells.push_back(figure(runs.recording(deck)));
    return cells;
  };
  MarkdownTable table({"", "the sample (quasi-static seat)", "dynamic seat, 0.1 ms", "dynamic seat, 0.05 ms", "2-D occupant"});
  table.row(row("EA onsets 21 / 24", cami::ea_onset_forces))
      .row(row("EA strokes 21 / 24", cami::ea_strokes))
      .row(row("lap-belt peaks, aisle / centre / window", cami::lap_belt_peaks))
      .row(row("lumbar loads", cami::lumbar_loads))
      .row(row("closest chest–thigh gaps", cami::chest_thigh_gaps));
  return table.text();
}

}  // namespace validation
