#pragma once
// Runs the seatsim executable (SEATSIM_EXE) as a user would, with a time limit, so that a test
// can see its exit code, what it printed, and whether it hung. Used by the robustness tests.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cli_test {

struct Result {
  int exit_code = -1;   // the exit status, or -1 when killed by a signal
  int signal = 0;       // the signal that ended it, if any
  bool timed_out = false;
  std::string out, err;
};

// A started seatsim process whose output is collected until it ends.
class Process {
 public:
  explicit Process(const std::vector<std::string>& args) {
    int out[2], err[2];
    if (::pipe(out) != 0 || ::pipe(err) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::dup2(err[1], 2);
      const int devnull = ::open("/dev/null", O_RDONLY);
      ::dup2(devnull, 0);
      ::close(out[0]), ::close(err[0]), ::close(out[1]), ::close(err[1]);
      std::vector<char*> argv;
      const std::string exe = SEATSIM_EXE;
      argv.push_back(const_cast<char*>(exe.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]), ::close(err[1]);
    out_ = out[0], err_ = err[0];
  }

  pid_t pid() const { return pid_; }

  // Reads until the process ends or `seconds` pass (then it is killed and timed_out is set).
  Result wait(double seconds) {
    Result r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
    int open = 2;
    while (open > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        r.timed_out = true;
        ::kill(pid_, SIGKILL);
        break;
      }
      if (::poll(fds, 2, static_cast<int>(left.count())) <= 0) continue;
      for (int k = 0; k < 2; ++k) {
        if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP))) continue;
        char buffer[4096];
        const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
        if (n <= 0) {
          ::close(fds[k].fd);
          fds[k].fd = -1;
          --open;
        } else {
          (k == 0 ? r.out : r.err).append(buffer, static_cast<size_t>(n));
        }
      }
    }
    for (pollfd& f : fds)
      if (f.fd >= 0) ::close(f.fd);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    return r;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;
};

inline Result run(const std::vector<std::string>& args, double seconds = 60.0) { return Process(args).wait(seconds); }

// A new empty folder for one test.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("seatsim-cli-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file below dir, relative, sorted.
inline std::vector<std::string> files_below(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator(); ++it)
    if (!it->is_directory()) files.push_back(std::filesystem::relative(it->path(), dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace cli_test
