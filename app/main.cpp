// seatsim: the command line. Each subcommand lives in cmd_<name>.cpp (see command.h).
#include <cstdlib>
#include <exception>
#include <iostream>

#include "app/command.h"
#include "seatsim/version.h"
#include "sim/core/atomic_file.h"

namespace {

// The last resort for an exception that escapes a thread: a message and exit 2, never an abort
// (and no core dump in a CI job).
[[noreturn]] void on_terminate() {
  sim::remove_temporaries();
  std::cerr << "seatsim: error: internal failure outside any command's error handling (please report it "
               "with the input that caused it)\n";
  std::_Exit(app::kExitBadInput);
}

}  // namespace

int main(int argc, char** argv) {
  std::set_terminate(on_terminate);
  CLI::App root{"seatsim: aircraft seat and occupant crash simulation, frames and test-comparison reports"};
  root.name("seatsim");
  root.set_version_flag("--version", std::string("seatsim ") + seatsim::kVersion);
  root.require_subcommand(1);
  root.fallthrough();  // --quiet may come after the subcommand too
  app::GlobalOptions global;
  root.add_flag("-q,--quiet", global.quiet, "No progress line")->configurable(false);
  int exit_code = app::kExitOk;
  app::add_run_command(root, global, exit_code);
  app::add_check_command(root, global, exit_code);
  app::add_render_command(root, global, exit_code);
  app::add_report_command(root, global, exit_code);
  app::add_compare_command(root, global, exit_code);
  app::add_criteria_command(root, global, exit_code);
  app::add_correlate_command(root, global, exit_code);
  app::add_schema_command(root, global, exit_code);
  app::add_study_command(root, global, exit_code);
  app::add_export_command(root, global, exit_code);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? app::kExitOk : app::kExitBadInput;
  }
  return exit_code;
}
