#pragma once
// `--set key.path=value` for the commands that read a deck (run, check): change any deck value
// without editing the file, validated as the deck is (sim/deck/overrides.h, docs/deck.md).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace app {

void add_set_option(CLI::App& command, std::vector<std::string>& assignments);

}  // namespace app
