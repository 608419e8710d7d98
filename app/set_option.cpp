#include "app/set_option.h"

namespace app {

void add_set_option(CLI::App& command, std::vector<std::string>& assignments) {
  command
      .add_option("--set", assignments,
                  "Override a deck value: key.path=value, a list element by its index (seat.places.0.pan_angle=7 deg); "
                  "repeatable, the deck's units, validated as the deck is")
      ->expected(1)  // one per --set, so that a positional argument after it is not taken for a second
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace app
