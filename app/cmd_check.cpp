// seatsim check DECK: validate a deck, build the model it describes (so that what only the model
// can find, e.g. a dynamic seat's massless node, is found too) and print a summary of it.
#include <iostream>

#include "app/command.h"
#include "app/confine_options.h"
#include "app/model_summary.h"
#include "app/outputs.h"
#include "app/set_option.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/surface_facing.h"

namespace app {

void add_check_command(CLI::App& root, const GlobalOptions&, int& exit_code) {
  struct Args {
    std::string deck;
    ConfineArgs confine;
    std::vector<std::string> set;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("check", "Validate a deck, print a summary of its model and what a run will cost (writes nothing)");
  cmd->add_option("DECK", a->deck, "Input deck (YAML)")->required();
  add_confine_options(*cmd, a->confine);
  add_set_option(*cmd, a->set);
  cmd->callback([a, &exit_code] {
    exit_code = guarded([&] {
      sim::LoadOptions options = load_options(a->confine);
      options.overrides = a->set;
      const sim::DeckSpec spec = sim::load_deck(a->deck, options);
      const sim::solver::Model model = sim::solver::build_model(spec);  // throws InputError as `run` would
      std::cout << model_summary(spec) << run_cost_summary(spec, model);
      // What the placement alone shows is wrong with the model (before any seating).
      print_warnings(sim::solver::surfaces_facing_away(model, sim::solver::initial_state(model)));
      return kExitOk;
    });
  });
}

}  // namespace app
