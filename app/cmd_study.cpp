// seatsim study STUDY.yaml -o DIR: run every point of a design study (docs/studies.md) as a child
// `seatsim run` of the base deck with the point's --set overrides, a pool of worker processes at a
// time, then write DIR/study.json, DIR/study.csv and the study report DIR/study.html, DIR/study.pdf
// (study_report/; --report-only rewrites these from the finished points). Each point i leaves
//   DIR/points/NNNN/       the run's ordinary outputs (no frames, no report)
//   DIR/points/NNNN.log    what the run printed on stderr
//   DIR/points/NNNN.json   its exit code and last message, written once it ended: a point with
//                          this record is finished and is not run again (resume)
// DIR/design.json holds the points and the base deck's hash: a folder of another study (or of this
// one after its deck or design changed) is refused instead of mixed.
#include <unistd.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/command.h"
#include "app/interrupt.h"
#include "app/process_pool.h"
#include "app/study_progress.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/deck/load_deck.h"
#include "sim/study/design.h"
#include "sim/study/load_study.h"
#include "sim/study/study_table.h"
#include "study_report/study_report.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using sim::study::Point;
using sim::study::PointOutcome;
using sim::study::StudySpec;

struct StudyArgs {
  std::string study;
  std::string out;
  int workers = 0;
  bool report_only = false;
};

std::string point_name(size_t index) {
  std::ostringstream s;
  s << std::setw(4) << std::setfill('0') << index;
  return s.str();
}

fs::path point_path(const fs::path& out, size_t index, const char* extension = "") {
  return out / "points" / (point_name(index) + extension);
}

std::vector<std::string> overrides_of(const StudySpec& s, const Point& p) {
  std::vector<std::string> set;
  for (size_t j = 0; j < s.factors.size(); ++j)
    if (p.values[j]) set.push_back(s.factors[j].key + "=" + *p.values[j]);
  return set;
}

Job point_job(const StudySpec& s, const Point& p, const fs::path& out, size_t index) {
  Job job;
  job.argv = {fs::read_symlink("/proc/self/exe").string(), "run", s.base.string(), "-o", point_path(out, index).string(),
              "-q", "--no-frames", "--no-report"};
  for (const std::string& set : overrides_of(s, p)) job.argv.insert(job.argv.end(), {"--set", set});
  job.log = point_path(out, index, ".log");
  return job;
}

// The last line the run printed (its error, when it failed).
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void record_point(const fs::path& out, size_t index, int exit_code) {
  const std::string message = exit_code == 0 ? "" : last_line(point_path(out, index, ".log"));
  const nlohmann::ordered_json j{{"exit_code", exit_code}, {"message", message}};
  sim::write_file_atomic(point_path(out, index, ".json"), j.dump(2) + "\n");
}

std::optional<PointOutcome> recorded_point(const fs::path& out, size_t index) {
  std::ifstream in(point_path(out, index, ".json"));
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in);
  PointOutcome o;
  o.exit_code = j.at("exit_code").get<int>();
  o.message = j.at("message").get<std::string>();
  return o;
}

// Creates DIR/points and DIR/design.json, or checks that DIR holds this very study.
void claim_study_folder(const fs::path& out, const StudySpec& s, const std::vector<Point>& points) {
  nlohmann::ordered_json design{{"base", s.base.filename().string()}, {"base_hash", sim::load_deck(s.base).hash}};
  for (const Point& p : points) design["points"].push_back(overrides_of(s, p));
  const std::string text = design.dump(2) + "\n";
  const fs::path file = out / "design.json";
  if (fs::exists(file)) {
    std::ifstream in(file);
    const std::string held{std::istreambuf_iterator<char>(in), {}};
    if (held != text)
      throw sim::InputError({out.string(), 0, 0}, "",
                            "holds the points of another study, or of this one before its base deck or design changed "
                            "(design.json differs); write to another folder or remove this one");
    return;
  }
  if (fs::exists(out) && !fs::is_directory(out)) throw sim::InputError({out.string(), 0, 0}, "", "is not a folder");
  if (fs::exists(out) && !fs::is_empty(out))
    throw sim::InputError({out.string(), 0, 0}, "", "holds files but no study (no design.json); write to an empty or new folder");
  fs::create_directories(out / "points");
  sim::write_file_atomic(file, text);
}

// The table of every finished point: its record, and its responses and verdict when it ran.
std::vector<PointOutcome> read_outcomes(const StudySpec& s, const std::vector<Point>& points, const fs::path& out) {
  std::vector<PointOutcome> table;
  for (size_t i = 0; i < points.size(); ++i) {
    PointOutcome o = *recorded_point(out, i);
    if (o.ok()) {
      o.responses = sim::study::read_responses(point_path(out, i), s.responses);
      o.verdict = sim::study::read_point_verdict(point_path(out, i));
    }
    table.push_back(std::move(o));
  }
  return table;
}

int write_results(const StudySpec& s, const std::vector<Point>& points, const fs::path& out) {
  const std::vector<PointOutcome> table = read_outcomes(s, points, out);
  sim::write_file_atomic(out / "study.json", sim::study::study_json(s, points, table));
  sim::write_file_atomic(out / "study.csv", sim::study::study_csv(s, points, table));
  study_report::write_study_report({s, points, table}, out);
  return kExitOk;
}

// --report-only: the folder must hold this study with every point finished.
int report_only(const StudySpec& s, const std::vector<Point>& points, const fs::path& out) {
  size_t missing = 0;
  for (size_t i = 0; i < points.size(); ++i) missing += !recorded_point(out, i).has_value();
  if (missing)
    throw sim::InputError({out.string(), 0, 0}, "", std::to_string(missing) + " of " + std::to_string(points.size()) +
                                                        " points have not run; run the study without --report-only");
  return write_results(s, points, out);
}

int study(const StudyArgs& a, const GlobalOptions& global) {
  const StudySpec s = sim::study::load_study(a.study);
  const std::vector<Point> points = sim::study::design_points(s);
  const fs::path out = a.out;
  if (a.report_only && !fs::exists(out / "design.json"))
    throw sim::InputError({out.string(), 0, 0}, "", "holds no study (no design.json); run the study first");
  claim_study_folder(out, s, points);  // also validates the base deck: a bad one is exit 2 before any point
  if (a.report_only) return report_only(s, points, out);

  std::vector<Job> jobs;
  std::vector<size_t> job_point;
  size_t failed_before = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (const std::optional<PointOutcome> done = recorded_point(out, i)) failed_before += !done->ok();
    else jobs.push_back(point_job(s, points[i], out, i)), job_point.push_back(i);
  }
  install_interrupt_handlers();
  StudyProgress progress(global.quiet, points.size(), points.size() - jobs.size(), failed_before);
  const int workers = a.workers > 0 ? a.workers : std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
  run_jobs(
      jobs, workers,
      [&](size_t job, int exit_code) {
        record_point(out, job_point[job], exit_code);
        progress.point_finished(exit_code != 0);
      },
      interrupt_requested);
  progress.done();
  if (interrupt_requested()) return interrupt_exit_code();

  return write_results(s, points, out);
}

}  // namespace

void add_study_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* cmd = root.add_subcommand("study", "Run a design study (docs/studies.md): every point of its design as a "
                                               "run of the base deck with overrides; study.json and study.csv");
  cmd->add_option("STUDY", a->study, "Study file (YAML)")->required();
  cmd->add_option("-o,--out", a->out, "Study folder (an interrupted study in it continues)")->required();
  cmd->add_option("--workers", a->workers, "Points run at once (0: one per core)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--report-only", a->report_only, "Run nothing: rewrite study.json, study.csv and the study report "
                                                  "from the finished points in the folder");
  cmd->callback([a, &global, &exit_code] { exit_code = guarded([&] { return study(*a, global); }); });
}

}  // namespace app
