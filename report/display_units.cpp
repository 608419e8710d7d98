#include "report/display_units.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace report {

DisplayUnit display_unit(std::string_view si_unit, sim::UnitSystem system) {
  const bool english = system == sim::UnitSystem::English;
  if (si_unit == "m/s^2") return {"g", 1.0 / sim::kStandardGravity};
  if (si_unit == "N") return english ? DisplayUnit{"lbf", 1.0 / sim::kPoundForce} : DisplayUnit{"kN", 1e-3};
  if (si_unit == "N*m") return english ? DisplayUnit{"lbf·in", 1.0 / (sim::kPoundForce * sim::kInch)} : DisplayUnit{"N·m", 1.0};
  if (si_unit == "s") return {"ms", 1e3};
  if (si_unit == "m") return english ? DisplayUnit{"in", 1.0 / sim::kInch} : DisplayUnit{"mm", 1e3};
  if (si_unit == "m/s") return english ? DisplayUnit{"ft/s", 1.0 / sim::kFoot} : DisplayUnit{"m/s", 1.0};
  if (si_unit == "Pa") return english ? DisplayUnit{"ksi", 1.0 / (1000.0 * sim::kPoundForce / (sim::kInch * sim::kInch))}
                                      : DisplayUnit{"MPa", 1e-6};
  if (si_unit == "J") return english ? DisplayUnit{"in·lbf", 1.0 / (sim::kPoundForce * sim::kInch)} : DisplayUnit{"J", 1.0};
  if (si_unit == "rad") return {"deg", 180.0 / std::numbers::pi};
  if (si_unit == "1" || si_unit.empty()) return {"", 1.0};
  return {std::string(si_unit), 1.0};
}

namespace {

// Replaces a leading '-' by U+2212 and "-0" by "0".
std::string tidy_minus(std::string s) {
  bool all_zero = true;
  for (char c : s)
    if (c >= '1' && c <= '9') all_zero = false;
  if (!s.empty() && s[0] == '-') {
    if (all_zero) return s.substr(1);
    return "\u2212" + s.substr(1);
  }
  return s;
}

}  // namespace

std::string format_number(double value, int significant) {
  if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "∞" : "−∞");
  if (value == 0.0) return "0";
  const double magnitude = std::floor(std::log10(std::abs(value)));
  char buf[64];
  if (magnitude >= 7 || magnitude < -4) {
    std::snprintf(buf, sizeof buf, "%.*e", significant - 1, value);
  } else {
    const int decimals = std::max(0, significant - 1 - static_cast<int>(magnitude));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return tidy_minus(buf);
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) return format_number(value);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return tidy_minus(buf);
}

std::string display_value(double value_si, std::string_view si_unit, sim::UnitSystem units, int significant) {
  const DisplayUnit du = display_unit(si_unit, units);
  const std::string v = format_number(value_si * du.scale, significant);
  return du.label.empty() ? v : v + " " + du.label;
}

}  // namespace report
