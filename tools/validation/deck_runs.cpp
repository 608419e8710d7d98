#include "tools/validation/deck_runs.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <stdexcept>

#include "sim/io/recording_io.h"

namespace validation {

namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace

DeckRuns::DeckRuns(std::filesystem::path seatsim, std::filesystem::path source, std::filesystem::path scratch)
    : seatsim_(std::move(seatsim)), source_(std::move(source)), scratch_(std::move(scratch)) {}

const sim::Recording& DeckRuns::recording(const std::string& deck) {
  if (const auto it = runs_.find(deck); it != runs_.end()) return it->second;
  std::string folder = deck;
  for (char& c : folder)
    if (c == '/') c = '_';
  const std::filesystem::path out = scratch_ / folder;
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(scratch_);
  const std::string command = quoted(seatsim_) + " --quiet run " + quoted(source_ / deck) + " -o " + quoted(out) +
                              " --no-frames --no-report 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start " + command);
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(deck + ": seatsim did not complete the run (" + command + "):\n" + output);
  return runs_.emplace(deck, sim::read_recording(out)).first->second;
}

}  // namespace validation
