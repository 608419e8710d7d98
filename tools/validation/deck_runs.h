#pragma once
// The runs the generated tables read: `seatsim --quiet run DECK -o SCRATCH/<deck> --no-frames
// --no-report` for each deck, once, its recording read back (recording.json and the channels hold
// every figure the tables print: criteria, structure margins, run facts, time histories).
#include <filesystem>
#include <map>
#include <string>

#include "sim/core/recording.h"

namespace validation {

class DeckRuns {
 public:
  // seatsim: the executable; source: the source tree the decks are named in; scratch: where the
  // runs write (one folder a deck, replaced by each run).
  DeckRuns(std::filesystem::path seatsim, std::filesystem::path source, std::filesystem::path scratch);

  // The recording of `deck` (a path relative to the source tree), run on first use. Throws
  // std::runtime_error with seatsim's output when the run does not complete (exit code not 0).
  const sim::Recording& recording(const std::string& deck);

  const std::filesystem::path& source() const { return source_; }

 private:
  std::filesystem::path seatsim_, source_, scratch_;
  std::map<std::string, sim::Recording> runs_;
};

}  // namespace validation
