// docs/validation.md §3: the helicopter troop seat (dynamic seat on a crash tube, 14 CFR 27.562
// Test 1): its convergence in the step, and what the converged run says.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/core/units.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

constexpr const char* kSample = "samples/helicopter-troop-seat/deck.yaml";
constexpr const char* kStroke = "seat.absorber.e11.stroke";
constexpr const char* kLumbar = "trooper.lumbar.force.z";
// The thesis's lumbar criterion, N (Mhaskar 2008).
constexpr double kLumbarCriterion = 6670.0;
// Where the load goes while the tube strokes: the harness and the floor at this time.
constexpr double kMidStroke = 0.06;

double at(const sim::Recording& run, const char* name, double t) {
  const sim::Channel& c = channel(run, name);
  for (size_t k = 0; k < run.time.size(); ++k)
    if (std::abs(run.time[k] - t) < 1e-9) return c.values[k];
  throw std::runtime_error(std::string("no sample of ") + name + " at t = " + std::to_string(t));
}

FigureText kN(double newton) { return FigureText().number(newton / 1000.0, 2, kLoad).text(" kN"); }

}  // namespace

FigureText helicopter_step(DeckRuns& runs) {
  MarkdownTable table({"dt_max", "steps", "crash-tube stroke", "lumbar peak"});
  const struct {
    const char* label;
    const char* deck;
    Tolerance steps;
  } rows[] = {{"0.25 ms", "validation/helicopter-troop-seat-0.25ms.yaml", kStepsBelowCap},
              {"0.1 ms (the sample)", kSample, kSteps},
              {"0.05 ms", "validation/helicopter-troop-seat-0.05ms.yaml", kSteps}};
  for (const auto& r : rows) {
    const sim::Recording& run = runs.recording(r.deck);
    table.row({r.label,
               FigureText().number(static_cast<double>(run.facts.steps), 0, r.steps),
               FigureText().number(std::abs(peak(run, kStroke).value) * 1000.0, 1, kLength).text(" mm"),
               kN(std::abs(peak(run, kLumbar).value))});
  }
  return table.text();
}

FigureText helicopter_sample(DeckRuns& runs) {
  const sim::Recording& run = runs.recording(kSample);
  const double stroke = std::abs(peak(run, kStroke).value);
  const std::optional<size_t> onset = first_above(run, kStroke, 1e-5);
  const std::optional<size_t> ended = first_above(run, kStroke, stroke - 1e-5);  // within 0.01 mm of its last
  if (!onset || !ended) throw std::runtime_error("the helicopter's crash tube does not stroke");
  const Peak lumbar = peak(run, kLumbar);
  const sim::CriterionResult& hic = criterion(run, "trooper", "hic");
  const sim::CriterionResult& head = criterion(run, "trooper", "head_peak");
  const double feet = at(run, "trooper.contact.foot_left_floor.force", kMidStroke) + at(run, "trooper.contact.foot_right_floor.force", kMidStroke);
  MarkdownTable table({"result", "value"});
  table.row({"crash tube", FigureText("strokes from ")
                               .number(run.time[*onset], 4, kEventTime)
                               .text(" s to ")
                               .number(run.time[*ended], 4, kEventTime)
                               .text(" s, ")
                               .number(stroke * 1000.0, 1, kLength)
                               .text(" mm in all (it has 254 mm)")})
      .row({"load paths at 0.060 s, mid-stroke",
            FigureText("lap belt ")
                .append(kN(at(run, "belt.harness.lap.force", kMidStroke)))
                .text(", shoulder straps ")
                .number(at(run, "belt.harness.shoulder_left.force", kMidStroke) / 1000.0, 2, kLoad)
                .text(" / ")
                .append(kN(at(run, "belt.harness.shoulder_right.force", kMidStroke)))
                .text(", feet on the floor ")
                .append(kN(feet))})
      .row({"lumbar load", FigureText("peak ")
                               .append(kN(std::abs(lumbar.value)))
                               .text(" at ")
                               .number(lumbar.time, 4, kEventTime)
                               .text(" s, ")
                               .number(std::abs(lumbar.value) / kLumbarCriterion, 2, kLoad)
                               .text(" × the 6.67 kN criterion")})
      .row({"head", FigureText("HIC ")
                        .number(hic.value, 0, kCriterion)
                        .text(" (window from ")
                        .number(hic.t_start, 3, kEventTime)
                        .text(" s); peak acceleration ")
                        .number(head.value / sim::kStandardGravity, 0, kCriterion)
                        .text(" g at ")
                        .number(head.t_start, 3, kEventTime)
                        .text(" s")});
  return table.text();
}

}  // namespace validation
