#include "app/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <map>

namespace app {
namespace {

// The child's pid, or -1 when it could not be started. fork and exec rather than posix_spawn for
// PR_SET_PDEATHSIG: a study killed outright (SIGKILL, a lost session) takes its running points
// with it (each is asked to stop, as by SIGTERM), instead of leaving them to write into point
// folders that the resumed study runs again.
pid_t start(const Job& job) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(128 + SIGTERM);  // the study died before the line above
  const int in = ::open("/dev/null", O_RDONLY), out = ::open("/dev/null", O_WRONLY);
  const int log = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || log < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(log, 2) < 0) ::_exit(127);
  ::execv(argv[0], argv.data());
  ::_exit(127);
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
