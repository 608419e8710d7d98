#pragma once
// Colour-scale limits fixed over the whole event, so a colour means the same force or stress on
// every frame, and the units the legends print them in (the deck's system).
#include <optional>
#include <string>

#include "sim/core/recording.h"

namespace render {

// Auto: StressRatio when any beam has a yield allowable (the margins' Fty), else Stress.
// StressRatio is |σ| / Fty on a fixed scale whose top is 1 (at or past yield); a beam without an
// allowable is drawn grey, not at a guessed colour.
enum class BeamColouring { Auto, Stress, PlasticStrain, StressRatio };

// The colouring Auto stands for in this recording; any other is itself.
BeamColouring resolve_colouring(const sim::Recording& rec, BeamColouring requested);

// The value a beam is coloured by (Pa, 1 or the ratio); empty: no colour applies (StressRatio
// without an allowable).
std::optional<double> beam_colour_value(const sim::SnapBeam& beam, BeamColouring colouring);

struct Legend {
  std::string title;       // "BELT FORCE"
  std::string unit;        // "kN"
  double max_si = 1.0;     // top of the scale, SI (N, Pa or 1)
  double display_factor = 1.0;  // shown value = SI value / display_factor
};

struct EventScales {
  Legend belt_force;      // belts coloured by tension
  Legend beam;            // beams coloured by stress, plastic strain or stress / Fty
  BeamColouring beam_colouring = BeamColouring::Stress;  // resolved (never Auto)
  double max_contact_force = 0.0;  // N, over the event: the longest force arrow
  bool has_belts = false;
  bool has_beams = false;
};

// Scans every snapshot. Zero maxima become a scale of one display unit so that nothing divides
// by zero and an unloaded belt is drawn at the bottom colour.
EventScales event_scales(const sim::Recording& rec, BeamColouring beam_colouring);

}  // namespace render
