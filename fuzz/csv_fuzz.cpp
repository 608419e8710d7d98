// Fuzz target "csv": the CSV test-data reader, sim::read_csv (header cells "name [unit]", unit
// parsing, separators, comments, numbers, time order).
//
// Input: the bytes of one CSV file. A bad file must end in sim::InputError; any other exception,
// a crash or a sanitizer report is a finding, and so is a result that breaks what test_data.h
// promises (time non-decreasing, as many values as times).
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "fuzz/fuzz_files.h"
#include "sim/core/error.h"
#include "sim/testdata/csv_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& scratch = seatsim_fuzz::fresh_scratch();
  seatsim_fuzz::write_scratch_file(scratch, "test.csv", input);
  try {
    const sim::TestData test = sim::read_csv((scratch / "test.csv").string());
    for (const sim::TestSignal& s : test.signals) {
      if (s.time.size() != s.values.size()) {
        std::fprintf(stderr, "csv_fuzz: %s has %zu times and %zu values\n", s.name.c_str(), s.time.size(), s.values.size());
        std::abort();
      }
      for (size_t k = 1; k < s.time.size(); ++k)
        if (s.time[k] < s.time[k - 1]) {
          std::fprintf(stderr, "csv_fuzz: %s: time decreases at sample %zu\n", s.name.c_str(), k);
          std::abort();
        }
    }
  } catch (const sim::InputError& e) {
    // the documented answer to a bad file; SEATSIM_FUZZ_VERBOSE=1 shows it
    if (std::getenv("SEATSIM_FUZZ_VERBOSE")) std::fprintf(stderr, "csv_fuzz: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csv_fuzz: exception other than sim::InputError escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
