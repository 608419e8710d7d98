// docs/validation.md §1.2: the CAMI A83-085 sample as it is, against SOM-TA 5.3's statements.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/core/units.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

// The EA planes (nodes 9–12 and 18–21) are 20.78 in apart: y = −14.06 and 6.72 in (nodes.yaml).
constexpr double kEaPlanes_in = 14.06 + 6.72;

FigureText solve(const sim::Recording& run) {
  return cami::solve(run)
      .text("; seat steps solved under lagged loads: ")
      .number(static_cast<double>(run.facts.seat_lagged_solves), 0, kExact);
}

FigureText ea_onsets(const sim::Recording& run) {
  FigureText t;
  for (const int ea : {cami::kAisleEa, cami::kWindowEa}) {
    const AbsorberStroke a = absorber_stroke(run, ea);
    if (!a.onset_time) throw std::runtime_error("EA " + std::to_string(ea) + " never strokes");
    t.text(ea == cami::kAisleEa ? "aisle EA 21 at " : "; window EA 24 at ")
        .number(*a.onset_time, 4, kEventTime)
        .text(" s and ")
        .number(*a.onset_force / sim::kPoundForce, 1, kOnsetLoad)
        .text(" lbf");
  }
  return t;
}

FigureText translation_and_yaw(const sim::Recording& run) {
  const double aisle = absorber_stroke(run, cami::kAisleEa).max_stroke / sim::kInch;
  const double window = absorber_stroke(run, cami::kWindowEa).max_stroke / sim::kInch;
  const double yaw_deg = std::atan(std::abs(aisle - window) / kEaPlanes_in) / sim::kDegree;
  return FigureText("largest strokes ")
      .append(cami::ea_strokes(run))
      .text(" (EA 21, aisle / EA 24, window): translation ")
      .number(0.5 * (aisle + window), 2, kLength)
      .text(" in, yaw share ")
      .number(0.5 * std::abs(aisle - window), 2, kLengthDifference)
      .text(" in (half their difference), ")
      .number(yaw_deg, 1, kAngleDifference)
      .text("° of pan yaw over the 20.78 in between the EA planes");
}

// The first chest–knee contact of each place (impact prediction), or "none".
FigureText chest_knee(const sim::Recording& run) {
  FigureText t;
  for (size_t i = 0; i < cami::kPlaces.size(); ++i) {
    const std::string prefix = std::string("chest_knee_") + cami::kPlaces[i].occupant + ":";
    const auto first = std::find_if(run.facts.impacts.begin(), run.facts.impacts.end(),
                                    [&](const sim::RunFacts::Impact& im) { return im.contact.rfind(prefix, 0) == 0; });
    t.text(i ? "; " : "").text(cami::kPlaces[i].label);
    if (first == run.facts.impacts.end()) {
      t.text(": none");
      continue;
    }
    // "chest_knee_window:window.upper_torso/window_thigh_left" → "left thigh"
    std::string body = first->contact.substr(first->contact.find('/') + 1);
    body = body.substr(body.find('_') + 1);
    if (const size_t side = body.rfind('_'); side != std::string::npos) body = body.substr(side + 1) + " " + body.substr(0, side);
    t.text(", " + body + ", at ").number(first->time, 4, kEventTime).text(" s and ").number(first->speed, 2, kSpeed).text(" m/s");
  }
  return t;
}

FigureText lap_belts(const sim::Recording& run) {
  FigureText t("peaks ");
  t.append(cami::lap_belt_peaks(run)).text(" (aisle / centre / window) at ");
  double jump = 0.0;
  for (size_t i = 0; i < cami::kPlaces.size(); ++i) {
    const std::string name = std::string("belt.lap_") + cami::kPlaces[i].occupant + ".lap.force";
    t.text(i ? " / " : "").number(peak(run, name).time, 3, kEventTime);
    jump = std::max(jump, largest_step(run, name));
  }
  return t.text(" s; largest change between 0.1 ms samples ").number(jump / 1000.0, 2, kLoadChange).text(" kN");
}

FigureText seating(const sim::Recording& run) {
  return FigureText()
      .number(static_cast<double>(fact_count(run, "seating")), 0, kSteps)
      .text(" adaptive steps over 0.5 s, residual speed ")
      .number(fact_number(run, "seating_residual_speed"), 3, kSpeed)
      .text(" m/s at the end");
}

}  // namespace

FigureText cami_sample(DeckRuns& runs) {
  const sim::Recording& run = runs.recording(cami::kSample);
  MarkdownTable table({"check", "result"});
  table.row({"the solve", solve(run)})
      .row({"EA onsets", ea_onsets(run)})
      .row({"seat translates rather than yaws", translation_and_yaw(run)})
      .row({"chest–knee contact (first, each place)", chest_knee(run)})
      .row({"lap-belt loads", lap_belts(run)})
      .row({"lumbar loads (aisle / centre / window)", cami::lumbar_loads(run)})
      .row({"the members", cami::members_past_yield(run)})
      .row({"seating", seating(run)});
  return table.text();
}

}  // namespace validation
