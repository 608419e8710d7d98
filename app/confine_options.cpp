#include "app/confine_options.h"

namespace app {

void add_confine_options(CLI::App& command, ConfineArgs& args) {
  command.add_flag("--confine", args.confine,
                   "Read files the deck names only from the deck's folder tree (relative paths, no links out)");
  command.add_option("--allow", args.allow, "With --confine: a further folder the deck may read from (repeatable)");
}

sim::LoadOptions load_options(const ConfineArgs& args) {
  sim::LoadOptions o;
  o.confine = args.confine || !args.allow.empty();
  for (const std::string& a : args.allow) o.allowed.emplace_back(a);
  return o;
}

}  // namespace app
