#include "app/study_progress.h"

#include <unistd.h>

#include <cmath>
#include <iostream>

#include "sim/core/seconds_since.h"

namespace app {

StudyProgress::StudyProgress(bool quiet, size_t total, size_t done, size_t failed)
    : quiet_(quiet), terminal_(::isatty(2)), total_(total), done_(done), failed_(failed) {
  print();
}

void StudyProgress::point_finished(bool failed) {
  ++done_, ++run_here_;
  failed_ += failed;
  print();
}

void StudyProgress::done() {
  if (!quiet_ && terminal_) std::cerr << "\n";
}

void StudyProgress::print() const {
  if (quiet_) return;
  std::cerr << (terminal_ ? "\r" : "") << "seatsim study: " << done_ << "/" << total_ << " points, " << failed_ << " failed";
  if (run_here_ > 0 && done_ < total_) {
    const double elapsed = sim::seconds_since(start_);
    std::cerr << ", ETA " << std::lround(elapsed / static_cast<double>(run_here_) * static_cast<double>(total_ - done_)) << " s";
  }
  std::cerr << (terminal_ ? "   " : "\n") << std::flush;
}

}  // namespace app
