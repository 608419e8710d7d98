#pragma once
// Running the seatsim executable on the FE-seat sample decks (samples/cami-a83-085, far25-562-*,
// helicopter-troop-seat) and reading what it wrote.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "command_output.h"
#include "sim/core/recording.h"
#include "sim/io/recording_io.h"

namespace fe_samples {

using test_command::CommandResult;  // output: stdout and stderr together

// "seatsim ARGS" -> exit code and output.
inline CommandResult run_seatsim(const std::string& args) {
  return test_command::run_command(std::string("\"") + SEATSIM_EXE + "\" " + args + " 2>&1");
}

inline std::string sample_deck(const std::string& folder) {
  return (std::filesystem::path(SEATSIM_SOURCE_DIR) / "samples" / folder / "deck.yaml").string();
}

inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// What `seatsim --quiet run DECK -o <temporary folder> FLAGS` left: the folder is read, then removed.
struct DeckRun {
  CommandResult result;
  std::optional<sim::Recording> recording;  // recording.json, when written
  std::string summary;                      // summary.json's text, empty when not written
  bool wrote_animation = false;
};

inline DeckRun run_deck(const std::string& deck, const std::string& flags = "--no-frames --no-report") {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("seatsim_" + std::filesystem::path(deck).stem().string() + "_" +
                                     std::filesystem::path(deck).parent_path().filename().string() + "_" +
                                     std::to_string(getpid()));
  std::filesystem::remove_all(out);
  DeckRun run;
  run.result = run_seatsim("--quiet run " + quoted(deck) + " -o " + quoted(out.string()) + " " + flags);
  run.wrote_animation = std::filesystem::exists(out / "animation.glb");
  if (std::filesystem::exists(out / "recording.json")) run.recording = sim::read_recording(out);
  if (std::ifstream in{out / "summary.json"})
    run.summary.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(out);
  return run;
}

// Runs a deck of tests/data/samples (run_deck).
inline DeckRun run_test_deck(const std::string& file, const std::string& flags = "--no-frames --no-report") {
  return run_deck((std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "samples" / file).string(), flags);
}

// An absorber's force (N, magnitude) at its first sample of stroke above `stroking` (m), that
// sample, and its largest stroke (m).
struct AbsorberOnset {
  std::optional<double> force_at_onset;
  size_t sample = 0;
  double max_stroke = 0.0;
};

inline AbsorberOnset absorber_onset(const sim::Channel& stroke, const sim::Channel& force, double stroking) {
  AbsorberOnset o;
  for (size_t k = 0; k < stroke.values.size(); ++k) {
    o.max_stroke = std::max(o.max_stroke, std::abs(stroke.values[k]));
    if (!o.force_at_onset && std::abs(stroke.values[k]) > stroking) {
      o.force_at_onset = std::abs(force.values[k]);
      o.sample = k;
    }
  }
  return o;
}

}  // namespace fe_samples
