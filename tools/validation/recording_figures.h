#pragma once
// What the generated tables read off a recording: named channels, their peaks and crossings,
// criteria by occupant and id. Each throws std::runtime_error naming what it did not find, so a
// renamed channel fails the generator (and the staleness test) instead of printing a zero.
#include <optional>
#include <string>
#include <string_view>

#include "sim/core/recording.h"

namespace validation {

const sim::Channel& channel(const sim::Recording& recording, std::string_view name);

// The largest |value| of a channel (samples that are NaN, untracked, are skipped), signed as it
// was, and when.
struct Peak {
  double value = 0.0;
  double time = 0.0;
  size_t sample = 0;
};
Peak peak(const sim::Recording& recording, std::string_view name);
// The smallest value of a channel (NaN samples skipped); empty when every sample is NaN.
std::optional<Peak> minimum(const sim::Recording& recording, std::string_view name);
// The first sample whose |value| exceeds `level`; empty when none does.
std::optional<size_t> first_above(const sim::Recording& recording, std::string_view name, double level);
// The largest change of a channel between two successive samples.
double largest_step(const sim::Recording& recording, std::string_view name);

// The criterion `id` of `occupant` ("" for a seat criterion).
const sim::CriterionResult& criterion(const sim::Recording& recording, std::string_view occupant, std::string_view id);

// The structure margin of element `id`.
const sim::ElementMargin& element(const sim::Recording& recording, int id);

// An absorber's stroke onset: the first sample of seat.absorber.e<ID>.stroke above 0.01 mm (well
// above round-off, while the 1 % stroke hardening adds only 0.3 N there) and its force there (N,
// magnitude), with its largest stroke (m).
struct AbsorberStroke {
  std::optional<double> onset_time, onset_force;
  double max_stroke = 0.0;
};
AbsorberStroke absorber_stroke(const sim::Recording& recording, int element);

// The integer in a run fact's text: "settled in 283 steps" → 283. Throws when the fact or the
// number is missing.
long fact_count(const sim::Recording& recording, const std::string& fact);
// The leading number of a run fact's text: "0.09641 m/s" → 0.09641.
double fact_number(const sim::Recording& recording, const std::string& fact);

}  // namespace validation
