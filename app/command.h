#pragma once
// Each subcommand of `seatsim` lives in its own app/cmd_<name>.cpp and registers itself on the
// root CLI11 app through one function declared here. The function adds the subcommand, its
// options and a callback that stores the exit code in `exit_code` (0 done, 1 criterion failed
// with --fail-on-criteria, 2 bad input, 3 diverged).
#include <CLI/CLI.hpp>
#include <functional>

namespace app {

enum ExitCode : int { kExitOk = 0, kExitCriterionFailed = 1, kExitBadInput = 2, kExitDiverged = 3 };

// Options every subcommand shares.
struct GlobalOptions {
  bool quiet = false;  // no progress line (also quiet when stderr is not a terminal)
};

void add_run_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_check_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_render_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_report_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_compare_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_criteria_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_correlate_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_schema_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_study_command(CLI::App& root, const GlobalOptions& global, int& exit_code);
void add_export_command(CLI::App& root, const GlobalOptions& global, int& exit_code);

// Runs `body`, turning the errors every command can meet into messages and exit codes:
// sim::InputError -> 2, sim::DivergenceError -> 3, anything else -> 2 with "error: ...".
int guarded(const std::function<int()>& body);

}  // namespace app
