#pragma once
// A Recording on disk, so that `seatsim render OUT` and `seatsim report OUT` work without
// re-solving:
//   OUT/channels/<group>.csv   one file per channel group; first column "time [s]", then one
//                              column per channel headed "name [unit]"; values printed with 10
//                              significant digits (the same bytes on every run)
//   OUT/recording.json         scene, snapshots, run facts (no wall time), criteria, test data
// Every file is written to a temporary name and renamed.
#include <filesystem>

#include "sim/core/recording.h"

namespace sim {

void write_channels_csv(const Recording& recording, const std::filesystem::path& out_dir);
void write_recording(const Recording& recording, const std::filesystem::path& out_dir);

// Which parts of a Recording on disk to read. `seatsim report` and `compare` need everything;
// `seatsim render` only recording.json (scene and snapshots): the channel CSVs are more than half
// of the reading time of a 0.3 s FE run (docs/performance.md).
struct RecordingParts {
  bool channels = true;  // channels/*.csv -> Recording::channels and Recording::time
};

// Reads what write_recording wrote (without the channels when !parts.channels: then
// Recording::channels and Recording::time stay empty). Throws InputError naming the file and what
// is wrong.
Recording read_recording(const std::filesystem::path& out_dir, const RecordingParts& parts = {});

}  // namespace sim
