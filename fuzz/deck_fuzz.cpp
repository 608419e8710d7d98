// Fuzz target "deck": the deck loader and the model build, sim::load_deck (YAML parse, !include,
// schema validation, unit conversion, occupant files, reference checks) followed by
// sim::solver::build_model on what it accepted.
//
// Input: a bundle (fuzz_files.h, marker "#=== file:"): the deck, then the files it includes or
// names as occupant models, each named relative to the deck's folder. A bad deck must end in
// sim::InputError; any other exception, a crash or a sanitizer report is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "fuzz/fuzz_files.h"
#include "sim/core/error.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& scratch = seatsim_fuzz::fresh_scratch();
  const std::vector<seatsim_fuzz::BundlePart> parts = seatsim_fuzz::split_bundle(input, "#=== file:");
  seatsim_fuzz::write_scratch_file(scratch, "deck/deck.yaml", parts[0].content);
  for (size_t i = 1; i < parts.size(); ++i) seatsim_fuzz::write_scratch_file(scratch, "deck/" + parts[i].name, parts[i].content);
  try {
    const sim::DeckSpec spec = sim::load_deck(scratch / "deck" / "deck.yaml");
    const sim::solver::Model model = sim::solver::build_model(spec);
    (void)model;
  } catch (const sim::InputError& e) {
    // the documented answer to a bad deck; SEATSIM_FUZZ_VERBOSE=1 shows it
    if (std::getenv("SEATSIM_FUZZ_VERBOSE")) std::fprintf(stderr, "deck_fuzz: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deck_fuzz: exception other than sim::InputError escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
