#pragma once
// What the CAMI A83-085 blocks share: the sample and its validation variants, its three places
// and its two energy absorbers.
#include <array>
#include <string>

#include "sim/core/recording.h"
#include "tools/validation/figure_text.h"

namespace validation::cami {

inline constexpr const char* kSample = "samples/cami-a83-085/deck.yaml";

struct Place {
  const char* occupant;  // the deck's name
  const char* label;     // as the docs write it
};
inline constexpr std::array<Place, 3> kPlaces{{{"aisle", "aisle"}, {"center", "centre"}, {"window", "window"}}};

// Element 21 is the aisle EA, 24 the window EA (SOM-TA Figure 43).
inline constexpr int kAisleEa = 21, kWindowEa = 24;

// "2.79 / 2.00 in": the largest strokes of EA 21 and EA 24.
FigureText ea_strokes(const sim::Recording& run);
// "1,400.6 / 2,800.2 lbf": the force of EA 21 and EA 24 at their first sample of stroke.
FigureText ea_onset_forces(const sim::Recording& run);
// "7.76 / 7.56 / 6.28 kN": the peak lap-belt loads, aisle / centre / window.
FigureText lap_belt_peaks(const sim::Recording& run);
// "2,603 / 3,184 / 1,258 N": the lumbar loads (far25.562 criterion), aisle / centre / window.
FigureText lumbar_loads(const sim::Recording& run);
// "2.03 / 1.61 / −0.24 in": each place's closest chest–thigh gap (negative: they overlap).
FigureText chest_thigh_gaps(const sim::Recording& run);
// The elastic members past their yield, with the worst, and the members that yielded, with the
// largest plastic strain: "21 of 31 elastic members past yield (warnings); the worst, ...".
FigureText members_past_yield(const sim::Recording& run);
// "reaches 0.300 s in 3,342 steps (86 rejected)"
FigureText solve(const sim::Recording& run);

}  // namespace validation::cami
