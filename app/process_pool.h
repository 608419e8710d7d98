#pragma once
// A local pool of worker processes: each job is a child process (fork and exec) with stdout to
// /dev/null and stderr to its log file, at most `workers` at a time, reaped with waitpid. No
// threads: the calling process only starts, waits and records. A child is asked to stop
// (SIGTERM) when the calling process dies.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace app {

struct Job {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::filesystem::path log;      // the child's stderr
};

// Runs `jobs` in order of index, at most `workers` at once, calling `finished(index, exit_code)`
// as each ends (exit code 128 + signal when a signal ended it, 127 when it could not start).
// Stops starting jobs once `stop()` is true, sends SIGTERM to those running and waits for them
// (they are not reported).
void run_jobs(const std::vector<Job>& jobs, int workers, const std::function<void(size_t, int)>& finished,
              const std::function<bool()>& stop);

}  // namespace app
