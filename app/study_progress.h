#pragma once
// The progress line of `seatsim study`: "seatsim study: 5/16 points, 1 failed, ETA 12 s", redrawn
// in place on a terminal, one line per point otherwise, nothing with --quiet. The ETA is the wall
// time per point finished by this run (so with the workers' parallelism) times the points left.
#include <chrono>
#include <cstddef>

namespace app {

class StudyProgress {
 public:
  // `done` points were finished by an earlier, interrupted run of the same study.
  StudyProgress(bool quiet, size_t total, size_t done, size_t failed);
  void point_finished(bool failed);
  void done();

 private:
  void print() const;

  bool quiet_, terminal_;
  size_t total_, done_, failed_, run_here_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace app
