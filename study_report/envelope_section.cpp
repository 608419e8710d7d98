#include "study_report/envelope_section.h"

#include "study_report/design_table.h"

namespace study_report {
namespace {

using report::Cell;
using report::Style;

// The labels of point i's factors [from, to), joined.
std::string joined(const StudyResults& res, size_t i, size_t from, size_t to) {
  std::string text;
  for (size_t j = from; j < to; ++j) {
    const std::string& l = res.points[i].labels[j];
    text += (text.empty() ? "" : ", ") + res.spec.factors[j].name + " " + (l.empty() ? "deck" : l);
  }
  return text;
}

// "Test 2, floor left, yaw right": the rule's factors of point i (a Test 1 has no yaw of its own).
std::string test_name(const StudyResults& res, size_t i) {
  const auto& l = res.points[i].labels;
  std::string text = l[0];
  if (!l[1].empty()) text += l[1] == "level" ? ", level floor" : ", floor " + l[1];
  if (!l[2].empty()) text += ", yaw " + l[2];
  return text;
}

bool passes(const StudyResults& res, size_t i) { return res.outcomes[i].ok() && res.outcomes[i].verdict.verdict == "pass"; }

// Why point i does not pass: the requirements it failed, or how its run or its judging ended.
std::string why_not(const StudyResults& res, size_t i) {
  const auto& o = res.outcomes[i];
  if (!o.ok()) return "the run " + o.status();
  std::string failed;
  for (const std::string& f : o.verdict.failed) failed += (failed.empty() ? "" : ", ") + f;
  if (!failed.empty()) return "fails " + failed;
  return o.verdict.verdict.empty() ? "has no verdict" : "is " + o.verdict.verdict + ": not every requirement was judged";
}

report::Table envelope_table(const StudyResults& res, size_t tests, size_t combos) {
  const size_t rule = res.spec.design.rule_factors, k = res.spec.factors.size();
  report::Table t;
  t.caption = "Pass/fail envelope: each required test (across) for each combination of the study's factors (down)";
  t.header.push_back(rule < k ? "point factors" : "");
  for (size_t c = 0; c < tests; ++c) t.header.push_back(test_name(res, c * combos));
  t.widths.assign(t.header.size(), 1.0);
  t.widths.front() = 1.3;
  t.numeric.assign(t.header.size(), false);
  for (size_t o = 0; o < combos; ++o) {
    std::vector<Cell> row{{rule < k ? joined(res, o, rule, k) : "the deck", Style::Strong}};
    bool any_fail = false;
    for (size_t c = 0; c < tests; ++c) {
      const size_t i = c * combos + o;
      Cell cell = verdict_cell(res, i);
      for (size_t k = 0; k < res.outcomes[i].verdict.failed.size(); ++k)
        cell.text += (k ? ", " : ": ") + res.outcomes[i].verdict.failed[k];
      any_fail = any_fail || !passes(res, i);
      row.push_back(cell);
    }
    t.rows.push_back(row);
    t.row_fail.push_back(any_fail);
  }
  return t;
}

}  // namespace

std::string matrix_verdict(const StudyResults& res) {
  bool all = true, failed = false;
  for (size_t i = 0; i < res.points.size(); ++i) {
    all = all && passes(res, i);
    failed = failed || !res.outcomes[i].ok() || !res.outcomes[i].verdict.failed.empty();
  }
  return all ? "PASS" : failed ? "FAIL" : "INCOMPLETE";
}

report::Section envelope_section(const StudyResults& res) {
  report::Section s{"envelope", "Certification envelope (" + res.spec.design.rule + ")", {}, false};
  // Points run test by test, each test over every combination of the study's own factors.
  size_t combos = 1;
  for (size_t j = res.spec.design.rule_factors; j < res.spec.factors.size(); ++j) combos *= res.spec.factors[j].levels.size();
  const size_t tests = res.points.size() / combos;
  size_t pass = 0;
  std::string failing;
  for (size_t i = 0; i < res.points.size(); ++i) {
    if (passes(res, i)) ++pass;
    else failing += "; point " + std::to_string(i) + " (" + test_name(res, i) + ") " + why_not(res, i);
  }
  const std::string verdict = matrix_verdict(res), n = std::to_string(res.points.size());
  const report::Style style = verdict == "PASS" ? Style::Pass : verdict == "FAIL" ? Style::Fail : Style::Strong;
  s.blocks.push_back(report::Paragraph{verdict == "PASS" ? "PASS: all " + n + " points pass every requirement."
                                                         : verdict + ": " + std::to_string(pass) + " of the " + n +
                                                               " points pass every requirement; of the others, " +
                                                               failing.substr(2) + ".",
                                       style});
  s.blocks.push_back(envelope_table(res, tests, combos));
  return s;
}

}  // namespace study_report
