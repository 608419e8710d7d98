#include "report/requirements_table.h"

#include "report/build_common.h"
#include "report/structure_section.h"

namespace report {
namespace {

Cell result_cell(const sim::Verdict& v) {
  if (v.reported) return {"reported", Style::Note};
  if (!v.pass) return {"not assessed", Style::Note};
  return *v.pass ? Cell{"pass", Style::Pass} : Cell{"FAIL", Style::Fail};
}

// "a.x,a.y" as "a.x, a.y": a list of channels may wrap between its names.
std::string spaced(std::string text) {
  for (size_t at = 0; (at = text.find(',', at)) != std::string::npos; ++at)
    if (at + 1 < text.size() && text[at + 1] != ' ') text.insert(at + 1, " ");
  return text;
}

std::string optional_value(const std::optional<double>& x, const std::string& unit, sim::UnitSystem units) {
  return x ? display_value(*x, unit, units) : "—";
}

Table requirements_table(const sim::Recording& rec, sim::UnitSystem units) {
  Table t;
  t.caption = "Requirements" + (rec.facts.rule.empty() ? std::string() : " of " + rec.facts.rule) +
              ", then the seat's model checks";
  t.header = {"Requirement", "What is judged", "Value", "Limit", "Result", "Where, and why"};
  t.widths = {1.4, 1.9, 0.8, 0.8, 0.75, 2.15};
  t.numeric = {false, false, true, true, false, false};
  for (const sim::Verdict& v : sim::all_verdicts(rec)) {
    const std::string why = spaced(v.where) + (v.where.empty() || v.note.empty() ? "" : "; ") + v.note +
                            (v.value && v.time > 0.0 ? " (at " + ms(v.time) + ")" : "");
    const std::string limit = v.limit ? (v.higher_is_worse ? "≤ " : "≥ ") + display_value(*v.limit, v.unit, units) : "—";
    t.rows.push_back({{v.requirement.empty() ? v.id : v.requirement, Style::Strong},
                      {v.title},
                      {optional_value(v.value, v.unit, units)},
                      {limit},
                      result_cell(v),
                      {why}});
    t.row_fail.push_back(v.pass && !*v.pass);
  }
  return t;
}

// "FAIL: 1 of 9 requirements is not met; 5 could not be assessed ... ; 1 is reported."
Paragraph verdict_sentence(const sim::VerdictCounts& n) {
  const auto of = [&](int k, const char* what) { return std::to_string(k) + " requirement" + (k == 1 ? "" : "s") +
                                                     " of " + std::to_string(n.judged()) + what; };
  std::string reported = n.reported ? " " + std::to_string(n.reported) + (n.reported == 1 ? " more is" : " more are") +
                                          " reported without a limit." : "";
  if (n.failed) {
    std::string open = n.not_assessed ? "; " + std::to_string(n.not_assessed) + " could not be assessed" : "";
    return {"FAIL: " + of(n.failed, n.failed == 1 ? " is not met" : " are not met") + open + "." + reported,
            Style::Fail};
  }
  if (n.not_assessed)
    return {"NOT ASSESSED: " + of(n.not_assessed, "") + " could not be judged (data missing, a paragraph seatsim does not model, or a model past its "
                "assumption: the table says which), so the run is not a pass; none failed." + reported,
            Style::Strong};
  if (n.passed) return {"PASS: all " + std::to_string(n.passed) + " requirements with a limit are met." + reported, Style::Pass};
  return {"REPORTED: no requirement with a limit was judged (no regulation); the values below are reported only." +
              reported, Style::Note};
}

}  // namespace

std::vector<Block> requirements_blocks(const sim::Recording& rec, sim::UnitSystem units) {
  std::vector<Block> out;
  const std::vector<sim::Verdict>& verdicts = sim::all_verdicts(rec);
  out.push_back(verdict_sentence(sim::count_verdicts(verdicts)));
  if (!verdicts.empty()) out.push_back(requirements_table(rec, units));
  if (!rec.facts.not_applicable.empty()) {
    std::string text = "Not applicable (the rule applies them only where the restraint has them): ";
    for (size_t i = 0; i < rec.facts.not_applicable.size(); ++i) text += (i ? "; " : "") + rec.facts.not_applicable[i];
    out.push_back(Paragraph{text + ".", Style::Note});
  }
  for (const std::string& w : grouped_warnings(rec.warnings)) out.push_back(Paragraph{w, Style::Fail});
  return out;
}

}  // namespace report
