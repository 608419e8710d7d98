// Fuzz target "isomme": the ISO-MME (ISO/TS 13499) reader, sim::read_isomme_test on a whole data
// set: the .mme header, the channel list Channel/<test>.chn and the channel files it leads to
// (header fields, NOVALUE, sample counts, channel-code mismatches).
//
// Input: parts separated by lines that start with "#=== " (fuzz_files.h; the rest of the line is
// ignored): test.mme, then Channel/test.chn, then Channel/test.001, test.002 ... (at most 9). A
// missing part is a missing file. A bad data set must end in sim::InputError; any other exception,
// a crash or a sanitizer report is a finding, and so is a signal with more or fewer values than
// times, or with time that decreases.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "fuzz/fuzz_files.h"
#include "sim/core/error.h"
#include "sim/testdata/isomme_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& scratch = seatsim_fuzz::fresh_scratch();
  const std::vector<seatsim_fuzz::BundlePart> parts = seatsim_fuzz::split_bundle(input, "#=== ");
  seatsim_fuzz::write_scratch_file(scratch, "test.mme", parts[0].content);
  if (parts.size() > 1) seatsim_fuzz::write_scratch_file(scratch, "Channel/test.chn", parts[1].content);
  for (size_t i = 2; i < parts.size() && i <= 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "Channel/test.%03zu", i - 1);
    seatsim_fuzz::write_scratch_file(scratch, name, parts[i].content);
  }
  try {
    const sim::TestData test = sim::read_isomme_test((scratch / "test.mme").string());
    for (const sim::TestSignal& s : test.signals) {
      if (s.time.size() != s.values.size()) {
        std::fprintf(stderr, "isomme_fuzz: %s has %zu times and %zu values\n", s.name.c_str(), s.time.size(),
                     s.values.size());
        std::abort();
      }
      for (size_t k = 1; k < s.time.size(); ++k)
        if (s.time[k] < s.time[k - 1]) {
          std::fprintf(stderr, "isomme_fuzz: %s: time decreases at sample %zu\n", s.name.c_str(), k);
          std::abort();
        }
    }
  } catch (const sim::InputError& e) {
    // the documented answer to a bad data set; SEATSIM_FUZZ_VERBOSE=1 shows it
    if (std::getenv("SEATSIM_FUZZ_VERBOSE")) std::fprintf(stderr, "isomme_fuzz: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isomme_fuzz: exception other than sim::InputError escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
