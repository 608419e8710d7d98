#pragma once
// How far a committed figure of docs/validation.md may lie from a rerun before its table is stale
// (the table of docs/validation.md §6 lists these with the measurements behind them).
//
// The same deck gives byte-identical outputs in one build, and measured, in another of the same
// compiler: the Release build (-O2) and the sanitizers' build (-O1, gcc 12.2) wrote the same
// channels for every deck the tables read. What another compiler or libm changes is round-off.
// Its effect was measured by moving one input of every occupant deck by a round-off-sized amount
// (each pelvis x by 1e-14 and by 1e-8 of itself) and rerunning everything: each tolerance below is
// at least three times the largest change it saw in a printed figure of its kind, and tighter
// than any of the stale figures issue 16 found (1.1 % to 5.4 %, and 283 seating steps against 277).
#include "tools/validation/figure_text.h"

namespace validation {

// Ids, counts of members, verdict words, t_end: printed the same.
inline constexpr Tolerance kExact{};
// Peak loads (belts, lumbar, supports, harness), largest change 0.16 %.
inline constexpr Tolerance kLoad{0.005, 0.0};
// An absorber's force at its first sample of stroke: its set load, 1.4e-5.
inline constexpr Tolerance kOnsetLoad{0.001, 0.0};
// The largest change between two channel samples: the sample's 1e-8, but a maximum of
// differences moves by tens of % in the runs that are not pinned at the step cap.
inline constexpr Tolerance kLoadChange{0.05, 0.0};
// Strokes, travel, permanent set: 0.14 %.
inline constexpr Tolerance kLength{0.005, 0.0};
// A half-difference of two strokes (in) and the yaw angle it makes (deg): the strokes' 0.5 %.
inline constexpr Tolerance kLengthDifference{0.0, 0.02};
inline constexpr Tolerance kAngleDifference{0.0, 0.1};
// Closest gaps (in), which may be near zero: 1e-8 in.
inline constexpr Tolerance kGap{0.0, 0.02};
// Member stresses and stress ratios (1.9e-6), strains (1.2e-5), margins of safety (absolute).
inline constexpr Tolerance kStress{0.005, 0.0};
inline constexpr Tolerance kStrain{0.005, 0.0};
inline constexpr Tolerance kMargin{0.0, 0.01};
// Injury criteria (lumbar, HIC, femur, head peak): 0.06 %.
inline constexpr Tolerance kCriterion{0.01, 0.0};
// Times of events and peaks (s): 0.4 ms, the channels' 0.1 ms samples.
inline constexpr Tolerance kEventTime{0.0, 0.001};
// Approach and residual speeds: 0.8 %.
inline constexpr Tolerance kSpeed{0.02, 0.0};
// Accepted steps of a run pinned at its step cap (the bs3 samples, the settling): unchanged.
inline constexpr Tolerance kSteps{0.01, 0.0};
// Accepted steps of a run whose controller works below the cap (dopri5 at rtol 1e-6, the
// helicopter at 0.25 ms): 1.5 %.
inline constexpr Tolerance kStepsBelowCap{0.05, 0.0};
// Rejected steps (the samples' unchanged; 20 % where the controller works below the cap).
inline constexpr Tolerance kRejectedSteps{0.1, 5.0};
// Seat steps solved under lagged loads: unchanged.
inline constexpr Tolerance kLaggedSteps{0.0, 1.0};
// The static analysis's load factor: unchanged.
inline constexpr Tolerance kLoadFactor{0.001, 0.0};
// The seat-only decks (no occupant, smooth): unchanged; their differences from the closed forms
// in percentage points.
inline constexpr Tolerance kSeatOnly{1e-5, 0.0};
inline constexpr Tolerance kSeatOnlyDifference{0.0, 0.001};

}  // namespace validation
