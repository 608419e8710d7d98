#pragma once
// Running a shell command from a test: its exit code and what it printed (stdout and stderr
// together when the command redirects 2>&1).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace test_command {

struct CommandResult {
  int exit_code = -1;  // -1: it could not be started, or a signal ended it
  std::string output;
};

inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace test_command
