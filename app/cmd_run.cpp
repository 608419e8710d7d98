// seatsim run DECK -o OUT: simulate a deck, then write channels, frames, animation and report.
#include <iostream>

#include "app/command.h"
#include "app/confine_options.h"
#include "app/interrupt.h"
#include "app/output_folder.h"
#include "app/outputs.h"
#include "app/progress.h"
#include "app/set_option.h"
#include "app/stage_timings.h"
#include "seatsim/version.h"
#include "sim/criteria/evaluate_criteria.h"
#include "sim/criteria/judge_requirements.h"
#include "sim/deck/load_deck.h"
#include "sim/io/recording_io.h"
#include "sim/solver/build_model.h"
#include "sim/solver/criteria_roles.h"
#include "sim/solver/simulate.h"

namespace app {
namespace {

struct RunArgs {
  std::string deck;
  std::string out;
  bool fail_on_criteria = false;
  bool no_frames = false;
  bool no_report = false;
  bool force = false;
  bool timings = false;
  int threads = 0;
  ConfineArgs confine;
  std::vector<std::string> set;
};

// The run's stages, each timed into `timings`.
int run_stages(const RunArgs& a, const GlobalOptions& global, StageTimings& timings) {
  // Everything that can reject the input happens before OUT is touched, and OUT is claimed
  // (checked, cleared of an earlier run's files, marked) before the solve.
  sim::LoadOptions options = load_options(a.confine);
  options.overrides = a.set;
  const sim::DeckSpec deck = timings.time("read deck", [&] { return sim::load_deck(a.deck, options); });
  const sim::solver::Model model = timings.time("read deck", [&] { return sim::solver::build_model(deck); });
  const OutputFolder out = OutputFolder::claim(a.out, a.force);
  install_interrupt_handlers();
  Progress progress(global.quiet);
  sim::Recording rec = timings.time("solve", [&] {
    return sim::solver::simulate(model, [&](double t, double t_end) {
      progress.update(t, t_end);
      return !interrupt_requested();
    });
  });
  const auto channels_start = std::chrono::steady_clock::now();
  rec.facts.program_version = seatsim::kVersion;
  rec.facts.deck_path = deck.path.filename().string();  // not the absolute path: outputs do not depend on where the deck is
  if (rec.facts.interrupted) rec.facts.interruption = interrupt_signal_name() + ": " + rec.facts.interruption;
  rec.scene.subtitle = deck.seat.name.empty() ? deck.description : deck.seat.name;
  rec.scene.seat = deck.seat.type.empty() ? "none (surfaces only)"
                   : deck.seat.type == "fe" ? (deck.seat.name.empty() ? "finite-element seat" : deck.seat.name)
                                            : "rigid seat" + (deck.seat.name.empty() ? "" : ": " + deck.seat.name);
  sim::solver::add_test_data(deck.test_data, deck.path.string(), rec);
  if (!model.rule.requirements.empty() && rec.time.size() >= 2)  // none when the run diverged while seating
    sim::evaluate_criteria(rec, sim::solver::criteria_mapping(model), model.rule);
  rec.facts.rule = model.rule.title;
  sim::judge_requirements(model.rule, rec);
  rec.facts.not_applicable = sim::not_applicable(model.rule, rec);
  progress.done(!rec.facts.completed() ? "" : "simulated " + std::to_string(rec.facts.steps) + " steps to t = " +
                                               std::to_string(rec.facts.t_end) + " s");
  print_ruptures(rec.structure);
  print_warnings(rec.warnings);
  sim::write_recording(rec, out.path());
  timings.add("channels and criteria", seconds_since(channels_start));
  if (rec.facts.interrupted) {
    write_interrupted(rec, out);
    return interrupt_exit_code();
  }
  OutputOptions o;
  o.frames = deck.output.frames && !a.no_frames;
  o.animation = deck.output.animation;
  o.report = deck.output.report && !a.no_report;
  o.threads = a.threads ? a.threads : deck.solver.threads;
  o.quiet = global.quiet;
  o.timings = &timings;
  write_products(rec, out, o);
  if (interrupt_requested()) return interrupt_exit_code();
  if (rec.facts.diverged) {
    std::cerr << "seatsim: " << rec.facts.divergence_message << "\n";
    return kExitDiverged;
  }
  const int failed = failed_criteria(rec);
  if (failed && !global.quiet) std::cerr << "seatsim: " << failed << " criterion or requirement check(s) failed\n";
  return failed && a.fail_on_criteria ? kExitCriterionFailed : kExitOk;
}

int run(const RunArgs& a, const GlobalOptions& global) {
  StageTimings timings;
  const int code = run_stages(a, global, timings);
  if (a.timings) timings.print(std::cerr);  // stderr, beside the progress lines: stdout stays the run's
  return code;
}

}  // namespace

void add_run_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand("run", "Simulate a deck and write channels, frames, animation and report");
  cmd->add_option("DECK", a->deck, "Input deck (YAML)")->required();
  cmd->add_option("-o,--out", a->out, "Output directory")->required();
  cmd->add_flag("--fail-on-criteria", a->fail_on_criteria, "Exit with code 1 when a criterion or a requirement (summary.json verdicts) fails");
  cmd->add_flag("--no-frames", a->no_frames, "Do not render frames");
  cmd->add_flag("--no-report", a->no_report, "Do not write the report");
  cmd->add_option("--threads", a->threads, "Render threads (0: the deck's setting, else one per core)");
  cmd->add_flag("--force", a->force, "Write into a folder that holds files seatsim did not write (they are kept and never read)");
  cmd->add_flag("--timings", a->timings,
                 "Print the wall time of each stage (read deck, solve, channels and criteria, animation.glb, frames, films, "
                 "report) to stderr; the outputs are unchanged");
  add_confine_options(*cmd, a->confine);
  add_set_option(*cmd, a->set);
  cmd->callback([a, &global, &exit_code] { exit_code = guarded([&] { return run(*a, global); }); });
}

}  // namespace app
