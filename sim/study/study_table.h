#pragma once
// study.json and study.csv: the design table with every response, in point order, then the
// statistics and quadratic surfaces of each numeric response. Nothing in them depends on how
// the points were run (no times, no worker count), so the same study gives the same bytes.
#include <string>
#include <vector>

#include "sim/study/design.h"
#include "sim/study/point_verdict.h"
#include "sim/study/responses.h"
#include "sim/study/study_spec.h"

namespace sim::study {

// How one point ended: its run's exit code (0 done) and, when not 0, the run's last message.
struct PointOutcome {
  int exit_code = 0;
  std::string message;
  PointResponses responses;  // read when exit_code is 0
  PointVerdict verdict;      // read when exit_code is 0

  bool ok() const { return exit_code == 0; }
  // "ok", "invalid" (exit 2: the point's deck was refused), "diverged" (3), "failed" (else).
  std::string status() const;
};

std::string study_json(const StudySpec& study, const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes);
std::string study_csv(const StudySpec& study, const std::vector<Point>& points, const std::vector<PointOutcome>& outcomes);

}  // namespace sim::study
