#include "sim/core/verdict.h"

#include "sim/core/recording.h"

namespace sim {

const std::vector<Verdict>& all_verdicts(const Recording& r) { return r.verdicts; }

VerdictCounts count_verdicts(const std::vector<Verdict>& verdicts) {
  VerdictCounts n;
  for (const Verdict& v : verdicts) {
    if (v.reported) ++n.reported;
    else if (!v.pass) ++n.not_assessed;
    else if (*v.pass) ++n.passed;
    else ++n.failed;
  }
  return n;
}

std::string verdict_word(const std::optional<bool>& pass) { return !pass ? "not assessed" : *pass ? "pass" : "fail"; }

std::string verdict_word(const Verdict& v) { return v.reported ? "reported" : verdict_word(v.pass); }

std::string overall_verdict(const Recording& r) {
  if (r.facts.diverged) return "diverged";
  if (r.facts.interrupted) return "interrupted";
  const VerdictCounts n = count_verdicts(all_verdicts(r));
  if (n.failed) return "fail";
  if (n.not_assessed) return "incomplete";
  return n.passed ? "pass" : "reported";  // nothing judged is not a pass
}

}  // namespace sim
