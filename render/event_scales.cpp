#include "render/event_scales.h"

#include <algorithm>
#include <cmath>

namespace render {

BeamColouring resolve_colouring(const sim::Recording& rec, BeamColouring requested) {
  if (requested != BeamColouring::Auto) return requested;
  for (const auto& snap : rec.snapshots)
    for (const auto& b : snap.beams)
      if (b.yield_allowable > 0.0) return BeamColouring::StressRatio;
  return BeamColouring::Stress;
}

std::optional<double> beam_colour_value(const sim::SnapBeam& beam, BeamColouring colouring) {
  switch (colouring) {
    case BeamColouring::PlasticStrain: return beam.plastic_strain;
    case BeamColouring::StressRatio:
      if (beam.is_absorber) return 0.0;  // an absorber has its stroke law, not a stress
      if (!(beam.yield_allowable > 0.0)) return std::nullopt;
      return std::abs(beam.stress) / beam.yield_allowable;
    default: return std::abs(beam.stress);
  }
}

EventScales event_scales(const sim::Recording& rec, BeamColouring requested) {
  const bool english = rec.scene.deck_units == sim::UnitSystem::English;
  EventScales s;
  s.beam_colouring = resolve_colouring(rec, requested);
  s.belt_force = english ? Legend{"BELT FORCE", "lbf", 0.0, sim::kPoundForce} : Legend{"BELT FORCE", "kN", 0.0, 1e3};
  if (s.beam_colouring == BeamColouring::Stress)
    s.beam = english ? Legend{"BEAM STRESS", "ksi", 0.0, 1e3 * sim::kPoundForce / (sim::kInch * sim::kInch)}
                     : Legend{"BEAM STRESS", "MPa", 0.0, 1e6};
  else if (s.beam_colouring == BeamColouring::PlasticStrain)
    s.beam = Legend{"PLASTIC STRAIN", "%", 0.0, 0.01};
  else
    s.beam = Legend{"STRESS / YIELD Fty", "RATIO", 1.0, 1.0};  // fixed: the top colour is yield and beyond
  for (const auto& snap : rec.snapshots) {
    for (const auto& b : snap.belts) s.belt_force.max_si = std::max(s.belt_force.max_si, b.force), s.has_belts = true;
    for (const auto& b : snap.beams) {
      if (s.beam_colouring != BeamColouring::StressRatio)
        s.beam.max_si = std::max(s.beam.max_si, beam_colour_value(b, s.beam_colouring).value_or(0.0));
      s.has_beams = true;
    }
    for (const auto& f : snap.forces) s.max_contact_force = std::max(s.max_contact_force, f.f_W.norm());
  }
  for (Legend* l : {&s.belt_force, &s.beam})
    if (!(l->max_si > 0.0)) l->max_si = l->display_factor;
  return s;
}

}  // namespace render
