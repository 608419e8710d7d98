#pragma once
// A finished run's channels as an ISO-MME test (`seatsim export OUT --iso-mme DIR`): every channel
// ISO/TS 13499 has a code for (isomme_code.h), as solved (unfiltered, filter class 0),
// accelerations in g, forces in N, moments in Nm. docs/iso-mme-export.md.
#include <string>
#include <vector>

#include "sim/core/recording.h"
#include "sim/testdata/isomme_writer.h"

namespace sim {

struct IsoMmeExport {
  IsoMmeTestOut test;
  std::vector<std::string> skipped;  // channels without a code here
  std::vector<std::string> notes;    // occupants past position 9, belts of no known occupant
};

// Throws sim::InputError (at `source`, the run's folder) when the run has no channels or its time
// is not uniformly sampled.
IsoMmeExport isomme_from_recording(const Recording& rec, const std::string& test_name, const std::string& source);

}  // namespace sim
