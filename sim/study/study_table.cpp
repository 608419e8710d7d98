#include "sim/study/study_table.h"

#include <sstream>

#include "sim/study/response_surface.h"
#include "sim/study/statistics.h"

namespace sim::study {
namespace {

using ordered_json = nlohmann::ordered_json;

const char* design_name(DesignType t) {
  switch (t) {
    case DesignType::FullFactorial: return "full_factorial";
    case DesignType::OneAtATime: return "one_at_a_time";
    case DesignType::LatinHypercube: return "latin_hypercube";
    case DesignType::CentralComposite: return "central_composite";
    case DesignType::MonteCarlo: return "monte_carlo";
    case DesignType::CertificationMatrix: return "certification_matrix";
  }
  return "";
}

ordered_json point_json(const StudySpec& s, size_t index, const Point& p, const PointOutcome& o) {
  ordered_json factors = ordered_json::object();
  for (size_t j = 0; j < s.factors.size(); ++j)
    factors[s.factors[j].name] = p.values[j] ? ordered_json(p.labels[j]) : ordered_json(nullptr);
  ordered_json responses = ordered_json::object();
  for (size_t r = 0; r < s.responses.size(); ++r)
    responses[s.responses[r].name] = o.ok() ? ordered_json(o.responses.values[r]) : ordered_json(nullptr);
  ordered_json j{{"index", index}, {"factors", factors}, {"status", o.status()}, {"exit_code", o.exit_code},
                 {"message", o.message}, {"responses", responses}};
  if (!o.responses.missing.empty()) j["missing"] = o.responses.missing;
  return j;
}

// The points where response r is a number and every factor has one: their factor numbers and values.
void numeric_samples(const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes, size_t r,
                     std::vector<std::vector<double>>* x, std::vector<double>* y) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (!outcomes[i].ok() || !outcomes[i].responses.values[r].is_number()) continue;
    y->push_back(outcomes[i].responses.values[r].get<double>());
    std::vector<double> row;
    for (const auto& n : points[i].numbers)
      if (n) row.push_back(*n);
    x->push_back(row.size() == points[i].numbers.size() ? row : std::vector<double>{});
  }
}

ordered_json analysis_json(const StudySpec& s, const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes) {
  ordered_json stats = ordered_json::object(), surfaces = ordered_json::object();
  for (size_t r = 0; r < s.responses.size(); ++r) {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    numeric_samples(points, outcomes, r, &x, &y);
    if (y.empty()) continue;
    const Statistics st = statistics_of(y);
    stats[s.responses[r].name] = {{"n", st.n}, {"mean", st.mean}, {"sd", st.sd}, {"min", st.min},
                                  {"q05", st.q05}, {"q95", st.q95}, {"max", st.max}};
    const bool all_numeric = std::none_of(x.begin(), x.end(), [](const auto& row) { return row.empty(); });
    if (const auto fit = all_numeric ? fit_quadratic(x, y) : std::nullopt)
      surfaces[s.responses[r].name] = {{"coding", {{"mid", fit->mid}, {"half", fit->half}}}, {"terms", fit->terms},
                                       {"coefficients", fit->coefficients}, {"r2", fit->r2}};
  }
  return {{"statistics", stats}, {"response_surfaces", surfaces}};
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_value(const nlohmann::json& v) {
  if (v.is_null()) return "";
  return csv_field(v.is_string() ? v.get<std::string>() : v.dump());
}

}  // namespace

std::string PointOutcome::status() const {
  switch (exit_code) {
    case 0: return "ok";
    case 2: return "invalid";
    case 3: return "diverged";
    default: return "failed";
  }
}

std::string study_json(const StudySpec& s, const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes) {
  ordered_json factors = ordered_json::array(), responses = ordered_json::array(), table = ordered_json::array();
  for (const Factor& f : s.factors) factors.push_back({{"name", f.name}, {"key", f.key}});
  for (const Response& r : s.responses) responses.push_back(r.name);
  size_t failed = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    table.push_back(point_json(s, i, points[i], outcomes[i]));
    failed += !outcomes[i].ok();
  }
  ordered_json j;
  j["schema"] = "seatsim.study/1";
  j["title"] = s.title;
  j["study"] = s.file.filename().string();
  j["base"] = s.base.filename().string();
  j["design"] = {{"type", design_name(s.design.type)}, {"points", points.size()}, {"seed", s.design.seed}};
  if (!s.design.rule.empty()) j["design"]["rule"] = s.design.rule;
  j["factors"] = factors;
  j["responses"] = responses;
  j["counts"] = {{"points", points.size()}, {"ok", points.size() - failed}, {"failed", failed}};
  j["points"] = table;
  j.update(analysis_json(s, points, outcomes));
  return j.dump(2) + "\n";
}

std::string study_csv(const StudySpec& s, const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes) {
  std::ostringstream out;
  out << "index";
  for (const Factor& f : s.factors) out << "," << csv_field(f.name);
  out << ",status";
  for (const Response& r : s.responses) out << "," << csv_field(r.name);
  out << "\n";
  for (size_t i = 0; i < points.size(); ++i) {
    out << i;
    for (size_t j = 0; j < s.factors.size(); ++j) out << "," << (points[i].values[j] ? csv_field(points[i].labels[j]) : "");
    out << "," << outcomes[i].status();
    for (size_t r = 0; r < s.responses.size(); ++r)
      out << "," << (outcomes[i].ok() ? csv_value(outcomes[i].responses.values[r]) : "");
    out << "\n";
  }
  return out.str();
}

}  // namespace sim::study
