#pragma once
// The verdict on one requirement: a rule's paragraph (14 CFR 25.562(c)(7)), a criterion with its
// limit, or a check of the structure against its allowables. What summary.json lists under
// "verdicts", junit.xml as test cases and the report in its tables.
//
// A verdict is never more confident than the model: `pass` is true or false only where a limit
// was checked against a computed value; it is empty ("not assessed") where data are missing, and
// `note` then says which. A requirement that sets no limit is "reported": its value is shown,
// it judges nothing, and it neither passes nor leaves the run incomplete.
#include <optional>
#include <string>
#include <vector>

namespace sim {

struct Recording;

struct Verdict {
  std::string id;           // stable key: "25.562(c)(7)", "seat.members.ultimate", "center.25.562(c)(2)"
  std::string requirement;  // the rule it judges: "14 CFR 25.562(c)(7)"; empty for a model check
  std::string title;        // "Every seat attachment holds"
  std::optional<double> value;  // the computed value in `unit` (empty: nothing computed)
  std::optional<double> limit;  // the limit in `unit` (empty: no limit known)
  std::string unit;             // "1", "N", "Pa"
  bool higher_is_worse = true;  // the limit is a maximum (false: a minimum)
  std::optional<bool> pass;     // empty: not assessed (or reported)
  bool reported = false;        // no limit by design: shown, never judged (pass stays empty)
  double time = 0.0;            // s, when the value was reached
  std::string where;            // "element 12, end i, fibre (y, z) = (9.5, 0) mm", "support at node 3"
  std::string note;             // why not assessed, or what the value means
  std::string source;           // where the requirement and its limit come from (regulation.h)
};

// A model assumption the run violated: its results stand, but are less trustworthy than the model
// claims (an element declared elastic carried a stress past its yield).
struct ModelWarning {
  std::string id;       // "seat.elastic_past_yield"
  std::string message;  // one sentence with the numbers
  double time = 0.0;    // s
  std::string where;    // "element 12"
  double ratio = 1.0;   // how far past the assumption: value / limit (4.48: stress 4.48 × yield)
};

struct VerdictCounts {
  int passed = 0, failed = 0, not_assessed = 0, reported = 0;
  int total() const { return passed + failed + not_assessed + reported; }
  int judged() const { return passed + failed + not_assessed; }  // what has (or lacks) a limit to meet
};

// Every verdict of a recording: its requirements in the rule's order (sim/criteria/
// judge_requirements.h), then the seat's model checks. Criteria judge nothing by themselves:
// each limit on a criterion belongs to a requirement, whose verdict this is.
const std::vector<Verdict>& all_verdicts(const Recording& recording);
VerdictCounts count_verdicts(const std::vector<Verdict>& verdicts);

// "pass", "fail", "not assessed" or "reported".
std::string verdict_word(const Verdict& verdict);
std::string verdict_word(const std::optional<bool>& pass);

// The run's verdict: "diverged" or "interrupted" (it did not reach t_end), "fail" (a verdict
// failed), "incomplete" (none failed, some could not be assessed: not a pass), "pass" (every
// requirement with a limit met), or "reported" (no requirement with a limit at all: regulation
// none; the values are shown and nothing is judged).
std::string overall_verdict(const Recording& recording);

}  // namespace sim
