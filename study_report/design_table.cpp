#include "study_report/design_table.h"

#include "study_report/study_columns.h"

namespace study_report {
namespace {

using report::Cell;
using report::Style;

Cell response_cell(const nlohmann::json& v) {
  if (v.is_number()) return {number_text(v.get<double>())};
  if (v.is_boolean()) return v.get<bool>() ? Cell{"true", Style::Pass} : Cell{"false", Style::Fail};
  if (v.is_string()) return {v.get<std::string>()};
  return {"—", Style::Note};
}

report::Table design_table(const StudyResults& res) {
  const auto& s = res.spec;
  report::Table t;
  t.caption = "Every point of the design, in run order (points/NNNN/ holds each run's outputs)";
  t.header.push_back("#");
  for (const auto& f : s.factors) t.header.push_back(f.name);
  t.header.push_back("status");
  for (size_t r = 0; r < s.responses.size(); ++r) t.header.push_back(response_axis(res, r));
  t.header.push_back("verdict");
  t.widths.assign(t.header.size(), 1.0);
  t.widths.front() = 0.45;
  t.numeric.assign(t.header.size(), false);
  for (size_t r = 0; r < s.responses.size(); ++r) t.numeric[s.factors.size() + 2 + r] = true;
  for (size_t i = 0; i < res.points.size(); ++i) {
    const auto& o = res.outcomes[i];
    std::vector<Cell> row{{std::to_string(i)}};
    for (const std::string& label : res.points[i].labels) row.push_back(label.empty() ? Cell{"deck", Style::Note} : Cell{label});
    row.push_back(o.ok() ? Cell{"ok"} : Cell{o.status(), Style::Fail});
    for (size_t r = 0; r < s.responses.size(); ++r)
      row.push_back(o.ok() ? response_cell(o.responses.values[r]) : Cell{"—", Style::Note});
    row.push_back(verdict_cell(res, i));
    t.rows.push_back(row);
    t.row_fail.push_back(!o.ok());
  }
  return t;
}

// "Point 3 diverged: <the run's last message>", one per point that did not finish.
std::vector<report::Block> failure_notes(const StudyResults& res) {
  std::vector<report::Block> out;
  for (size_t i = 0; i < res.outcomes.size(); ++i) {
    const auto& o = res.outcomes[i];
    if (!o.ok())
      out.push_back(report::Paragraph{"Point " + std::to_string(i) + " " + o.status() + " (exit " +
                                          std::to_string(o.exit_code) + "): " + o.message, Style::Fail});
    for (const std::string& m : o.responses.missing)
      out.push_back(report::Paragraph{"Point " + std::to_string(i) + ": no value for " + m, Style::Note});
  }
  return out;
}

}  // namespace

Cell verdict_cell(const StudyResults& res, size_t i) {
  const auto& o = res.outcomes[i];
  if (!o.ok()) return {o.status(), Style::Fail};
  const std::string& v = o.verdict.verdict;
  if (v == "pass") return {"pass", Style::Pass};
  if (v == "fail") return {"FAIL", Style::Fail};
  return {v.empty() ? "—" : v, Style::Note};
}

report::Section design_section(const StudyResults& res) {
  report::Section s{"design", "Design table", {}, false};
  s.blocks.push_back(design_table(res));
  for (report::Block& b : failure_notes(res)) s.blocks.push_back(std::move(b));
  return s;
}

}  // namespace study_report
