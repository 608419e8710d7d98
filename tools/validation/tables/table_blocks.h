#pragma once
// The writers of the generated blocks (blocks.cpp lists them with their decks), one file each.
#include "tools/validation/deck_runs.h"
#include "tools/validation/figure_text.h"

namespace validation {

FigureText cami_sample(DeckRuns& runs);
FigureText cami_integrators(DeckRuns& runs);
FigureText cami_variants(DeckRuns& runs);
FigureText cami_structure(DeckRuns& runs);
FigureText far25_562(DeckRuns& runs);
FigureText helicopter_step(DeckRuns& runs);
FigureText helicopter_sample(DeckRuns& runs);
FigureText far25_561(DeckRuns& runs);
FigureText seat_only_checks(DeckRuns& runs);

}  // namespace validation
