#include "study_report/study_columns.h"

#include <algorithm>
#include <cstdio>

namespace study_report {
namespace {

using sim::study::DesignType;
using sim::study::Factor;

// The unit a level is written with ("190 GPa" -> "GPa"), or "".
std::string written_unit(const std::string& level) {
  const size_t space = level.find(' ');
  return space == std::string::npos ? "" : level.substr(space + 1);
}

std::string unit_of(const Factor& f) {
  if (!f.unit.empty()) return f.unit;
  return f.levels.empty() ? "" : written_unit(f.levels.front());
}

}  // namespace

std::vector<std::optional<double>> response_values(const StudyResults& res, size_t r) {
  std::vector<std::optional<double>> y;
  for (const sim::study::PointOutcome& o : res.outcomes) {
    const bool number = o.ok() && r < o.responses.values.size() && o.responses.values[r].is_number();
    y.push_back(number ? std::optional(o.responses.values[r].get<double>()) : std::nullopt);
  }
  return y;
}

std::string response_axis(const StudyResults& res, size_t r) {
  std::string unit = res.spec.responses[r].unit;
  for (const sim::study::PointOutcome& o : res.outcomes)
    if (unit.empty() && o.ok() && r < o.responses.units.size()) unit = o.responses.units[r];
  return res.spec.responses[r].name + " [" + (unit.empty() ? "-" : unit) + "]";
}

bool numeric_factor(const StudyResults& res, size_t j) {
  return std::all_of(res.points.begin(), res.points.end(), [&](const sim::study::Point& p) { return p.numbers[j].has_value(); });
}

std::vector<std::string> factor_levels(const StudyResults& res, size_t j) {
  std::vector<std::string> levels;
  for (const sim::study::Point& p : res.points)
    if (std::find(levels.begin(), levels.end(), p.labels[j]) == levels.end()) levels.push_back(p.labels[j]);
  return levels;
}

std::string factor_axis(const StudyResults& res, size_t j) {
  const Factor& f = res.spec.factors[j];
  if (numeric_factor(res, j)) {
    const std::string unit = unit_of(f);
    return f.name + (unit.empty() ? " [deck unit]" : " [" + unit + "]");
  }
  std::string text = f.name + " (level:";
  const std::vector<std::string> levels = factor_levels(res, j);
  for (size_t k = 0; k < levels.size(); ++k)
    text += " " + std::to_string(k + 1) + " = " + (levels[k].empty() ? "deck's own" : levels[k]) + (k + 1 < levels.size() ? "," : "");
  return text + ")";
}

std::vector<double> factor_coordinates(const StudyResults& res, size_t j) {
  const bool numeric = numeric_factor(res, j);
  const std::vector<std::string> levels = factor_levels(res, j);
  std::vector<double> x;
  for (const sim::study::Point& p : res.points) {
    const auto at = std::find(levels.begin(), levels.end(), p.labels[j]) - levels.begin();
    x.push_back(numeric ? *p.numbers[j] : static_cast<double>(at + 1));
  }
  return x;
}

Samples numeric_samples(const StudyResults& res, size_t r) {
  std::vector<std::vector<double>> columns;
  for (size_t j = 0; j < res.spec.factors.size(); ++j) columns.push_back(factor_coordinates(res, j));
  const std::vector<std::optional<double>> y = response_values(res, r);
  Samples s;
  for (size_t i = 0; i < y.size(); ++i) {
    if (!y[i]) continue;
    s.y.push_back(*y[i]);
    s.x.emplace_back();
    for (const std::vector<double>& c : columns) s.x.back().push_back(c[i]);
  }
  return s;
}

std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

bool level_design(const sim::study::StudySpec& spec) {
  const DesignType t = spec.design.type;
  return t == DesignType::FullFactorial || t == DesignType::OneAtATime || t == DesignType::CertificationMatrix;
}

}  // namespace study_report
