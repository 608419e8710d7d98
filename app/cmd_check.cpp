// seatsim check DECK: validate a deck, build the model it describes (so that what only the model
// can find, e.g. a dynamic seat's massless node, is found too) and print a summary of it.
#include <iostream>

#include "app/command.h"
#include "app/model_summary.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"

namespace app {

void add_check_command(CLI::App& root, const GlobalOptions&, int& exit_code) {
  auto deck = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("check", "Validate a deck and print a summary of its model (writes nothing)");
  cmd->add_option("DECK", *deck, "Input deck (YAML)")->required();
  cmd->callback([deck, &exit_code] {
    exit_code = guarded([&] {
      const sim::DeckSpec spec = sim::load_deck(*deck);
      (void)sim::solver::build_model(spec);  // throws InputError as `run` would
      std::cout << model_summary(spec);
      return kExitOk;
    });
  });
}

}  // namespace app
