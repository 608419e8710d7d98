// docs/validation.md §2: 14 CFR 25.562 Tests 1 and 2 on the CAMI seat, judged by the
// regulation's limits (no measured data exist to compare with).
#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/units.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

// "a / b / c" of one criterion over the three places.
FigureText per_place(const sim::Recording& run, const char* id, int decimals, const char* unit) {
  FigureText t;
  for (size_t i = 0; i < cami::kPlaces.size(); ++i)
    t.text(i ? " / " : "").number(criterion(run, cami::kPlaces[i].occupant, id).value, decimals, kCriterion);
  return t.text(unit);
}

FigureText femur(const sim::Recording& run) {
  double largest = 0.0;
  for (const cami::Place& p : cami::kPlaces)
    for (const char* id : {"femur_left", "femur_right"}) largest = std::max(largest, criterion(run, p.occupant, id).value);
  return FigureText().number(largest, 0, kCriterion).text(" N");
}

FigureText over_limit(const sim::Recording& run) {
  std::string list;
  for (const sim::CriterionResult& c : run.criteria)
    if (c.limit && !c.pass()) {
      const auto place = std::find_if(cami::kPlaces.begin(), cami::kPlaces.end(), [&](const cami::Place& p) { return c.occupant == p.occupant; });
      list += (list.empty() ? "" : ", ") + std::string(place == cami::kPlaces.end() ? c.occupant.c_str() : place->label) + " " + c.label;
    }
  return list.empty() ? FigureText("none") : FigureText(list);
}

FigureText strokes_mm(const sim::Recording& run) {
  return FigureText()
      .number(absorber_stroke(run, cami::kAisleEa).max_stroke * 1000.0, 1, kLength)
      .text(" / ")
      .number(absorber_stroke(run, cami::kWindowEa).max_stroke * 1000.0, 1, kLength)
      .text(" mm");
}

}  // namespace

FigureText far25_562(DeckRuns& runs) {
  MarkdownTable table({"test", "solve", "seat steps lagged", "EA strokes 21 / 24", "lumbar loads (limit 6,672 N)", "HIC (limit 1000)",
                       "largest femur load (limit 10,008 N)", "criteria over their limit"});
  for (const auto& [label, deck] : {std::pair{"Test 1", "samples/far25-562-test1/deck.yaml"}, std::pair{"Test 2", "samples/far25-562-test2/deck.yaml"}}) {
    const sim::Recording& run = runs.recording(deck);
    table.row({label, cami::solve(run), FigureText().number(static_cast<double>(run.facts.seat_lagged_solves), 0, kLaggedSteps),
               strokes_mm(run), per_place(run, "lumbar_load", 0, " N"), per_place(run, "hic", 0, ""), femur(run), over_limit(run)});
  }
  return table.text();
}

}  // namespace validation
