#pragma once
// Pieces shared by the single-run and the comparison document builders.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/display_units.h"
#include "report/document.h"
#include "report/report.h"
#include "sim/core/recording.h"

namespace report {

// '*' matches any run of characters.
bool glob_match(std::string_view pattern, std::string_view text);

// A time history ready to plot: SI values and the time axis.
struct Curve {
  std::string name;
  std::string unit;
  std::vector<double> time;    // s
  std::vector<double> values;  // SI
  int cfc = 0;                 // the class the channel was filtered at (Channel::cfc); 0: as solved
};

// One time-history panel: the channels that go on it, in display order.
struct Panel {
  std::string id;        // file stem
  std::string title;
  std::string quantity;
  std::vector<Curve> curves;  // channel values, plus computed resultants
};

// The panels of channels::kTopics for `rec`, split so that none has more than
// kMaxSeriesPerPanel curves. Curves are references by value (copies); fine at report sizes.
std::vector<Panel> collect_panels(const sim::Recording& rec);

// Channels that no panel shows (listed in a table so nothing is silently dropped), by group.
std::vector<const sim::Channel*> unplotted_channels(const sim::Recording& rec, const std::vector<Panel>& panels);

// Series of a curve in display units (time in ms).
Series to_series(const Curve& c, sim::UnitSystem units, Rgb color, Dash dash, std::string label);

// The quantity a channel of `rec` records ("acceleration", "force"); "" when there is none so named.
std::string channel_quantity(const sim::Recording& rec, std::string_view channel);

// "Acceleration [g]" for a quantity ("acceleration") and SI unit.
std::string axis_label(std::string_view quantity, std::string_view si_unit, sim::UnitSystem units);


// A time in s as "12.3 ms" (three significant digits), how every table shows a time.
std::string ms(double t);

// "pass" / "FAIL" / "reported" cells of a criterion.
Cell verdict_cell(const sim::CriterionResult& c);

// "CFC 1000", or "none" for a curve used as recorded.
std::string filter_text(const std::optional<int>& cfc);

// The crash pulse figures (acceleration with the minimum pulse behind, velocity).
std::vector<Figure> pulse_figures(const std::vector<const sim::Recording*>& runs, const std::vector<std::string>& labels,
                                  sim::UnitSystem units, const std::optional<MinimumPulse>& minimum);

// Occupant display names in SceneInfo order, plus "" (seat) when a criterion has no occupant.
std::vector<std::string> criteria_owners(const sim::Recording& rec);

// A filename-safe copy of `text` (letters, digits, '_', '-').
std::string slug(std::string_view text);

std::string capitalize(std::string_view text);

// The seat for the manifests: its name and kind, and the beam and absorber count of an FE seat.
std::string seat_description(const sim::Recording& rec);

}  // namespace report
