// docs/validation.md §5: the seat-only check decks of tests/data/samples, each against its hand
// calculation or closed form (the tests that guard them hold the reasoning for each tolerance).
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/core/units.h"
#include "tests/oracles/bent_cantilever.h"
#include "tests/oracles/rigid_plastic_stroke.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

std::string deck(const char* file) { return std::string("tests/data/samples/") + file; }

const sim::RunFacts::StaticCollapse& collapse(const sim::Recording& run) {
  if (!run.facts.static_collapse) throw std::runtime_error(run.facts.deck_path + " ran no static analysis to collapse");
  return *run.facts.static_collapse;
}

struct Check {
  FigureText what, closed_form, seatsim;
  double exact = 0.0, computed = 0.0;
};

// Portal frame, columns h = 2 m, solid 40 × 80 mm steel at σy = 250 MPa: the sway mechanism of
// four hinges, H_c = 4·M_p/h, M_p = σy·b·d²/4.
Check portal(DeckRuns& runs) {
  const double Mp = 250e6 * 0.04 * 0.08 * 0.08 / 4.0, Hc = 4.0 * Mp / 2.0;
  const double H = collapse(runs.recording(deck("static_portal_collapse.yaml"))).limit_load;
  return {"portal frame pushed sideways to collapse (`static_portal_collapse.yaml`)",
          FigureText("4·M_p/h = ").number(Hc / 1000.0, 2, kExact).text(" kN"),
          FigureText("limit load ").number(H / 1000.0, 2, kSeatOnly).text(" kN"), Hc, H};
}

// Tube cantilever 0.5 m, 40 × 3 mm steel, under a 10 N tip load: δ = P·L³/(3EI).
Check cantilever_tip(DeckRuns& runs) {
  const double EI = 200e9 * M_PI / 64.0 * (std::pow(0.04, 4) - std::pow(0.034, 4)), tip = 10.0 * std::pow(0.5, 3) / (3.0 * EI);
  const double x = channel(runs.recording(deck("seat_only_cantilever_tip.yaml")), "seat.node.n5.displacement.x").values.back();
  return {"tube cantilever under a tip load (`seat_only_cantilever_tip.yaml`)",
          FigureText("P·L³/3EI = ").number(tip * 1e6, 4, kExact).text(" µm"),
          FigureText("tip ").number(x * 1e6, 4, kSeatOnly).text(" µm"), tip, x};
}

// Solid 20 × 40 mm cantilever bent by an end moment to 3× its first-yield curvature and unloaded:
// the permanent set at zero moment (tests/oracles/bent_cantilever.h).
Check springback(DeckRuns& runs) {
  const oracles::BentCantilever beam{200e9, 250e6, 0.02, 0.04, 0.5};
  const double kappa_max = 3.0 * beam.first_yield_curvature();
  const double set = beam.permanent_set(kappa_max, beam.moment(kappa_max));
  const sim::Recording& run = runs.recording(deck("static_cantilever_springback.yaml"));
  const sim::Channel& lambda = channel(run, "seat.static.load_factor");
  const sim::Channel& u = channel(run, "seat.static.displacement");
  // The deflection where the moment returns to zero on the way back, interpolated between increments.
  std::optional<double> kept;
  for (size_t k = 1; k < lambda.values.size(); ++k)
    if (u.values[k] > u.values[k - 1] && lambda.values[k - 1] > 0.0 && lambda.values[k] <= 0.0) {
      const double f = lambda.values[k - 1] / (lambda.values[k - 1] - lambda.values[k]);
      kept = -(u.values[k - 1] + f * (u.values[k] - u.values[k - 1]));
    }
  if (!kept) throw std::runtime_error("the springback deck's moment never returns to zero");
  return {"cantilever bent past yield and unloaded (`static_cantilever_springback.yaml`)",
          FigureText("permanent set ").number(set * 1000.0, 3, kExact).text(" mm"),
          FigureText().number(*kept * 1000.0, 3, kSeatOnly).text(" mm"), set, *kept};
}

// 83 kg on a flat 8,902 N crash tube, 37 g / 68 ms triangle, no gravity: the stroke at 68 ms
// (tests/oracles/rigid_plastic_stroke.h).
Check crash_tube(DeckRuns& runs) {
  const double T = 0.068, s = oracles::triangle_pulse_stroke(37.0 * sim::kStandardGravity, T, 8902.0 / 83.0);
  const sim::Recording& run = runs.recording(deck("dynamic_crash_tube.yaml"));
  const sim::Channel& stroke = channel(run, "seat.absorber.e1.stroke");
  const size_t k = static_cast<size_t>(std::lround(T / 1e-3));
  if (k >= stroke.values.size()) throw std::runtime_error("the crash-tube deck ends before 68 ms");
  return {"mass on a flat crash tube, dynamic seat (`dynamic_crash_tube.yaml`)",
          FigureText("stroke at 68 ms ").number(s * 1000.0, 1, kExact).text(" mm"),
          FigureText().number(stroke.values[k] * 1000.0, 1, kSeatOnly).text(" mm"), s, stroke.values[k]};
}

}  // namespace

FigureText seat_only_checks(DeckRuns& runs) {
  MarkdownTable table({"check (tests/data/samples)", "closed form", "seatsim", "difference"});
  for (Check (*check)(DeckRuns&) : {portal, cantilever_tip, springback, crash_tube}) {
    const Check c = check(runs);
    const double difference = 100.0 * (c.computed - c.exact) / c.exact;
    table.row({c.what, c.closed_form, c.seatsim,
               FigureText().signed_number(difference, 4, kSeatOnlyDifference).text(" %")});
  }
  return table.text();
}

}  // namespace validation
