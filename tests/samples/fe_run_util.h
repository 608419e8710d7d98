#pragma once
// Running the seatsim executable on the FE-seat sample decks (samples/cami-a83-085, far25-562-*,
// helicopter-troop-seat) and reading what it wrote.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fe_samples {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// "seatsim ARGS" -> exit code and output.
inline CommandResult run_seatsim(const std::string& args) {
  const std::string command = std::string("\"") + SEATSIM_EXE + "\" " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string sample_deck(const std::string& folder) {
  return (std::filesystem::path(SEATSIM_SOURCE_DIR) / "samples" / folder / "deck.yaml").string();
}

inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace fe_samples
