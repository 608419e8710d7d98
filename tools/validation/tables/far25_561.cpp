// docs/validation.md §4: the CAMI seat's static analysis to collapse under the 14 CFR 25.561
// forward 9 g ultimate loads (samples/far25-561-static-forward): the reference loads are the
// ultimate loads, so the load factor λ is the margin.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/core/units.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

constexpr const char* kSample = "samples/far25-561-static-forward/deck.yaml";
constexpr const char* kLambdaChannel = "seat.static.load_factor";
constexpr const char* kTravelChannel = "seat.static.displacement";

// The driven node's travel (in) where λ first reaches 1, interpolated between increments.
std::optional<double> travel_at_ultimate(const sim::Recording& run) {
  const sim::Channel& lambda = channel(run, kLambdaChannel);
  const sim::Channel& u = channel(run, kTravelChannel);
  for (size_t k = 1; k < lambda.values.size(); ++k)
    if (lambda.values[k - 1] < 1.0 && lambda.values[k] >= 1.0) {
      const double f = (1.0 - lambda.values[k - 1]) / (lambda.values[k] - lambda.values[k - 1]);
      return std::abs(u.values[k - 1] + f * (u.values[k] - u.values[k - 1])) / sim::kInch;
    }
  return std::nullopt;
}

}  // namespace

FigureText far25_561(DeckRuns& runs) {
  const sim::Recording& run = runs.recording(kSample);
  if (!run.facts.static_collapse) throw std::runtime_error(std::string(kSample) + " ran no static analysis to collapse");
  const sim::RunFacts::StaticCollapse& c = *run.facts.static_collapse;
  const sim::Channel& lambda = channel(run, kLambdaChannel);
  FigureText onsets;
  for (const int ea : {cami::kAisleEa, cami::kWindowEa}) {
    const std::optional<size_t> k = first_above(run, "seat.absorber.e" + std::to_string(ea) + ".stroke", 1e-5);
    if (!k) throw std::runtime_error("EA " + std::to_string(ea) + " never strokes in " + kSample);
    const double force = std::abs(channel(run, "seat.absorber.e" + std::to_string(ea) + ".force").values[*k]);
    onsets.text(ea == cami::kAisleEa ? "EA 21 at λ = " : "; EA 24 at λ = ")
        .number(lambda.values[*k], 3, kLoadFactor)
        .text(", ")
        .number(force / sim::kPoundForce, 0, kOnsetLoad)
        .text(" lbf");
  }
  const std::optional<double> ultimate = travel_at_ultimate(run);
  MarkdownTable table({"result", "value"});
  table.row({"the EAs start to stroke", onsets})
      .row({"the ultimate load (λ = 1)", ultimate ? FigureText("reached after ").number(*ultimate, 2, kLength).text(" in of node-7 travel")
                                                  : FigureText("not reached")})
      .row({"largest load factor", FigureText("λ = ")
                                       .number(c.limit_load_factor, 3, kLoadFactor)
                                       .text(" (")
                                       .number(c.limit_load / sim::kPoundForce, 0, kLoad)
                                       .text(" lbf) at ")
                                       .number(std::abs(c.control_at_limit) / sim::kInch, 2, kLength)
                                       .text(c.limit_passed ? " in, a limit point" : " in, still rising: no limit point")});
  return table.text();
}

}  // namespace validation
