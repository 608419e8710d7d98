// seatsim report OUT [--test FILE [--map MAPFILE]]: rebuild the report of a finished run without
// re-solving, optionally with a new test overlay (kept in recording.json for later reports).
#include <iostream>

#include "app/command.h"
#include "app/output_folder.h"
#include "sim/core/error.h"
#include "app/minimum_pulse.h"
#include "report/report.h"
#include "app/test_overlay.h"
#include "sim/io/recording_io.h"

namespace app {

void add_report_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  struct Args {
    std::string out, test, map;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("report", "Rebuild the report of a finished run (no re-solving)");
  cmd->add_option("OUT", args->out, "Output directory of `seatsim run`")->required();
  cmd->add_option("--test", args->test, "Test file (CSV or ISO-MME) to overlay and rate, replacing the run's test overlays");
  cmd->add_option("--map", args->map, "Test mapping file (YAML: channels: [{test: ..., sim: ...}]); "
                                      "default: the run's own test mapping")->needs("--test");
  cmd->callback([args, &global, &exit_code] {
    exit_code = guarded([&] {
      const std::string* out = &args->out;
      // Everything that can refuse the test is done before the folder is marked.
      OutputFolder::require_finished(*out);
      sim::Recording rec = sim::read_recording(*out);
      if (!args->test.empty()) replace_test_overlays(rec, args->test, args->map);
      const OutputFolder folder = OutputFolder::reopen(*out);
      if (!args->test.empty()) sim::write_recording(rec, folder.path());
      report::ReportOptions o;
      o.frames = report::frames_from_files(folder.path(), folder.written_files());
      o.minimum_pulse = minimum_pulse(rec);
      report::write_report(rec, folder.path(), o);
      folder.finish();
      if (!global.quiet) std::cerr << "seatsim: wrote " << *out << "/report.html, report.pdf, summary.json, junit.xml\n";
      return kExitOk;
    });
  });
}

namespace {

// Whether two folder names lead to the same folder (either may not exist yet).
bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ec_a, ec_b;
  const std::filesystem::path pa = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ec_a);
  const std::filesystem::path pb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), ec_b);
  return !ec_a && !ec_b && pa == pb;
}

}  // namespace

void add_compare_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  struct Args {
    std::string a, b, out, label_a = "A", label_b = "B", test, map;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("compare", "Write one report with two finished runs overlaid (A against B)");
  cmd->add_option("OUT_A", args->a, "Output directory of run A")->required();
  cmd->add_option("OUT_B", args->b, "Output directory of run B")->required();
  cmd->add_option("-o,--out", args->out, "Directory for the comparison report")->required();
  cmd->add_option("--label-a", args->label_a, "Legend label of run A");
  cmd->add_option("--label-b", args->label_b, "Legend label of run B");
  cmd->add_flag("--force", args->force, "Write into a folder that holds files seatsim did not write (they are kept)");
  cmd->add_option("--test", args->test, "Test file (CSV or ISO-MME) to overlay on both runs and rate each against "
                                        "(the runs' own folders are not changed)");
  cmd->add_option("--map", args->map, "Test mapping file (YAML: channels: [{test: ..., sim: ...}]); "
                                      "default: each run's own test mapping")->needs("--test");
  cmd->callback([args, &global, &exit_code] {
    exit_code = guarded([&] {
      for (const std::string& run : {args->a, args->b})
        if (same_folder(run, args->out))
          throw sim::InputError({args->out}, "-o", "is the folder of a compared run (" + run +
                                                       "); the comparison goes into a folder of its own");
      sim::Recording a = sim::read_recording(args->a), b = sim::read_recording(args->b);
      // In memory only: the comparison rates both runs against the test and leaves their folders as they are.
      if (!args->test.empty())
        for (sim::Recording* rec : {&a, &b}) replace_test_overlays(*rec, args->test, args->map);
      report::ReportOptions o;
      o.minimum_pulse = minimum_pulse(a);  // run A's standard (the comparison plots along its direction)
      const OutputFolder folder = OutputFolder::claim(args->out, args->force);
      report::write_comparison(a, b, {args->label_a, args->label_b}, folder.path(), o);
      folder.finish();
      if (!global.quiet) std::cerr << "seatsim: wrote " << args->out << "/report.html, report.pdf\n";
      return kExitOk;
    });
  });
}

}  // namespace app
