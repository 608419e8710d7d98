#pragma once
// SI -> display units. Data stay SI; only what is printed or plotted is converted:
// accelerations in g, forces in kN (SI decks) or lbf (english decks), time in ms, ...
#include <string>
#include <string_view>

#include "sim/core/units.h"

namespace report {

struct DisplayUnit {
  std::string label;   // "g", "kN", "lbf", "ms"; "" for a dimensionless value
  double scale = 1.0;  // display value = SI value * scale
};

// The display unit for a value whose SI unit is `si_unit` ("m/s^2", "N", "N*m", "s", "m", "Pa",
// "J", "m/s", "1"). An unknown unit displays as itself with scale 1.
DisplayUnit display_unit(std::string_view si_unit, sim::UnitSystem system);

// Time axis of every time-history plot.
inline DisplayUnit time_display_unit() { return {"ms", 1000.0}; }

// "%.*g"-like formatting with a fixed number of significant digits, no exponent for the usual
// engineering range, "−" for minus (U+2212 reads better in tables). Deterministic.
std::string format_number(double value, int significant = 4);
// Fixed decimals.
std::string format_fixed(double value, int decimals);

// Value with unit in display units: "41.2 g", "4.817 kN", "1007" (dimensionless).
std::string display_value(double value_si, std::string_view si_unit, sim::UnitSystem units, int significant = 4);

}  // namespace report
