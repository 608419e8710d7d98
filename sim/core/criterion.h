#pragma once
// The verdict on one injury or load criterion for one occupant, as summary.json, junit.xml and
// the report show it. Values and limits are in `unit` (SI, or the criterion's own unit such as
// "1" for HIC); the report may convert for display.
#include <optional>
#include <string>

namespace sim {

struct CriterionResult {
  std::string occupant;          // occupant name, e.g. "center"; empty for a seat criterion
  std::string id;                // stable key: "hic15", "lumbar_load", "femur_left", ...
  std::string label;             // "HIC (15 ms window)"
  double value = 0.0;
  std::string unit;              // "1", "N", "N*m", "m/s^2"
  std::optional<double> limit;   // same unit; unset: reported only
  bool higher_is_worse = true;   // a limit is a maximum (false: a minimum)
  std::string regulation;        // "14 CFR 25.562(c)(5)"
  std::string channel;           // source channel name
  double t_start = 0.0;          // window start or time of the peak, s
  double t_end = 0.0;            // window end (= t_start for a peak), s
  std::optional<int> cfc;        // SAE J211 class its input was filtered at (or recorded at); unset: unfiltered

  // (limit - value) / limit for a maximum, (value - limit) / limit for a minimum; 0 without a limit.
  double margin() const;
  // True without a limit.
  bool pass() const;
};

}  // namespace sim
