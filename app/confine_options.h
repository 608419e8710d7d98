#pragma once
// `--confine` and `--allow DIR` for the commands that read a deck (run, check): a deck from a
// pull request or another lab then reads only files inside its own folder tree and the allowed
// folders (sim/core/input_file.h, docs/robustness.md "Decks from others").
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sim/deck/load_deck.h"

namespace app {

struct ConfineArgs {
  bool confine = false;
  std::vector<std::string> allow;
};

void add_confine_options(CLI::App& command, ConfineArgs& args);

sim::LoadOptions load_options(const ConfineArgs& args);

}  // namespace app
