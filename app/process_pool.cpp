#include "app/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <map>

extern char** environ;

namespace app {
namespace {

// The child's pid, or -1 when it could not be started.
pid_t start(const Job& job) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return error == 0 ? pid : -1;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

}  // namespace

void run_jobs(const std::vector<Job>& jobs, int workers, const std::function<void(size_t, int)>& finished,
              const std::function<bool()>& stop) {
  std::map<pid_t, size_t> running;
  size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (!stop() && next < jobs.size() && static_cast<int>(running.size()) < workers) {
      const pid_t pid = start(jobs[next]);
      if (pid < 0) finished(next, 127);
      else running[pid] = next;
      ++next;
    }
    if (stop()) {
      for (const auto& [pid, index] : running) ::kill(pid, SIGTERM);
      next = jobs.size();
    }
    if (running.empty()) continue;
    // Polled, not blocking: the handlers of SIGINT and SIGTERM restart a blocked waitpid, and a
    // stop must reach the running children at once, not when one of them ends.
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      ::usleep(2'000);
      continue;
    }
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t index = it->second;
    running.erase(it);
    if (!stop()) finished(index, exit_code_of(status));
  }
}

}  // namespace app
