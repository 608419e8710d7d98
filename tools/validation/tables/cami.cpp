#include "tools/validation/tables/cami.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/core/units.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tolerances.h"

namespace validation::cami {

namespace {

// The figures of the three places, "a / b / c".
template <class Figure>
FigureText per_place(Figure figure) {
  FigureText t;
  for (size_t i = 0; i < kPlaces.size(); ++i) t.text(i ? " / " : "").append(figure(kPlaces[i]));
  return t;
}

}  // namespace

FigureText ea_strokes(const sim::Recording& run) {
  return FigureText()
      .number(absorber_stroke(run, kAisleEa).max_stroke / sim::kInch, 2, kLength)
      .text(" / ")
      .number(absorber_stroke(run, kWindowEa).max_stroke / sim::kInch, 2, kLength)
      .text(" in");
}

FigureText ea_onset_forces(const sim::Recording& run) {
  FigureText t;
  for (const int ea : {kAisleEa, kWindowEa}) {
    const AbsorberStroke a = absorber_stroke(run, ea);
    if (!a.onset_force) throw std::runtime_error("EA " + std::to_string(ea) + " of " + run.facts.deck_path + " never strokes");
    t.text(ea == kAisleEa ? "" : " / ").number(*a.onset_force / sim::kPoundForce, 1, kOnsetLoad);
  }
  return t.text(" lbf");
}

FigureText lap_belt_peaks(const sim::Recording& run) {
  return per_place([&](const Place& p) {
           const double peak_N = std::abs(peak(run, std::string("belt.lap_") + p.occupant + ".lap.force").value);
           return FigureText().number(peak_N / 1000.0, 2, kLoad);
         })
      .text(" kN");
}

FigureText lumbar_loads(const sim::Recording& run) {
  return per_place([&](const Place& p) { return FigureText().number(criterion(run, p.occupant, "lumbar_load").value, 0, kLoad); })
      .text(" N");
}

FigureText chest_thigh_gaps(const sim::Recording& run) {
  return per_place([&](const Place& p) {
           // The gap channels are NaN while the chest is out of the contact's range.
           std::optional<double> closest;
           for (const char* side : {"left", "right"}) {
             const std::string o = p.occupant;
             if (const std::optional<Peak> m = minimum(run, o + ".contact.upper_torso_" + o + "_thigh_" + side + ".gap"))
               closest = std::min(closest.value_or(m->value), m->value);
           }
           return closest ? FigureText().number(*closest / sim::kInch, 2, kGap) : FigureText("out of range");
         })
      .text(" in");
}

FigureText members_past_yield(const sim::Recording& run) {
  std::vector<const sim::ElementMargin*> past, yielded;
  for (const sim::ElementMargin& e : run.structure.elements) {
    if (e.elastic_past_yield()) past.push_back(&e);
    if (e.plastic_strain > 0.0) yielded.push_back(&e);
  }
  FigureText t;
  if (!past.empty()) {
    const sim::ElementMargin& worst = **std::max_element(past.begin(), past.end(), [](auto* a, auto* b) {
      return std::abs(a->stress.value) / *a->yield_for_warning < std::abs(b->stress.value) / *b->yield_for_warning;
    });
    t.number(static_cast<double>(past.size()), 0, kExact)
        .text(" of ")
        .number(static_cast<double>(run.structure.elements.size()), 0, kExact)
        .text(" elastic members past yield (warnings); the worst, element " + std::to_string(worst.element) + " (" +
              worst.section + "), at ")
        .number(std::abs(worst.stress.value) / *worst.yield_for_warning, 2, kStress)
        .text(" × its yield");
  }
  if (!yielded.empty()) {
    const sim::ElementMargin& most = **std::max_element(
        yielded.begin(), yielded.end(), [](auto* a, auto* b) { return a->plastic_strain < b->plastic_strain; });
    t.text(past.empty() ? "" : "; ")
        .number(static_cast<double>(yielded.size()), 0, kExact)
        .text(" of ")
        .number(static_cast<double>(run.structure.elements.size()), 0, kExact)
        .text(" members yield; the largest plastic strain ")
        .number(100.0 * most.plastic_strain, 1, kStrain)
        .text(" % (element " + std::to_string(most.element) + ", " + most.section + ")");
  }
  return t.str().empty() ? FigureText("none") : t;
}

FigureText solve(const sim::Recording& run) {
  return FigureText("reaches ")
      .number(run.facts.t_end, 3, kExact)
      .text(" s in ")
      .number(static_cast<double>(run.facts.steps), 0, kSteps)
      .text(" steps (")
      .number(static_cast<double>(run.facts.rejected_steps), 0, kRejectedSteps)
      .text(" rejected)");
}

}  // namespace validation::cami
