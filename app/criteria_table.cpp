#include "app/criteria_table.h"

#include <algorithm>
#include <cctype>

#include "report/display_units.h"

namespace app {
namespace {

std::string time_range(const sim::CriterionResult& r) {
  const report::DisplayUnit ms = report::time_display_unit();
  const std::string start = report::format_number(r.t_start * ms.scale);
  return r.t_end > r.t_start ? start + " to " + report::format_number(r.t_end * ms.scale) : start;
}

// Columns padded to their widest cell (by UTF-8 code points, so "−" counts once).
std::string aligned(const std::vector<std::vector<std::string>>& rows) {
  const auto width_of = [](const std::string& s) {
    return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
  };
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], width_of(row[c]));
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - width_of(row[c]) + 2, ' ');
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

std::string occupant_label(const std::string& occupant) {
  const bool iso_code = occupant.size() == 2 && std::isdigit(static_cast<unsigned char>(occupant[0])) &&
                        std::isdigit(static_cast<unsigned char>(occupant[1]));
  if (!iso_code) return occupant.empty() ? "-" : occupant;
  return occupant + " (test object " + occupant.substr(0, 1) + ", position " + occupant.substr(1, 1) + ")";
}

std::string format_criteria_table(const std::vector<sim::CriterionResult>& results, sim::UnitSystem units) {
  std::vector<std::vector<std::string>> rows = {
      {"occupant", "criterion", "value", "unit", "limit", "margin", "verdict", "at [ms]", "clause"}};
  for (const sim::CriterionResult& r : results) {
    const report::DisplayUnit du = report::display_unit(r.unit, units);
    rows.push_back({occupant_label(r.occupant), r.id, report::format_number(r.value * du.scale),
                    du.label.empty() ? "-" : du.label, r.limit ? report::format_number(*r.limit * du.scale) : "-",
                    r.limit ? report::format_number(100.0 * r.margin()) + " %" : "-",
                    r.limit ? (r.pass() ? "pass" : "FAIL") : "-", time_range(r), r.regulation.empty() ? "-" : r.regulation});
  }
  return aligned(rows);
}

}  // namespace app
