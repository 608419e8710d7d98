// Tests `seatsim study` (app/cmd_study.cpp, app/process_pool.cpp) end to end on the seat-only
// cantilever of tests/data/study/: every point of a full factorial in E and I has the tip
// deflection P·L³/3EI, a quadratic surface fits it with R² > 0.999, study.json is the same for
// 1 and 2 workers and after an interrupted or partly deleted study is resumed (finished points
// are not run again), a Monte-Carlo study reports mean, sd and 5 %/95 % quantiles, and a point
// whose deck is refused is recorded as such without stopping the study.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/study/statistics.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::read_text;
using nlohmann::json;

// Removes, once the tests of this process are done, the folders they made (cli_test::fresh_dir
// names them seatsim-cli-<name>-<pid>): study folders of every test of tests/study.
class RemoveTestFolders : public ::testing::Environment {
 public:
  void TearDown() override {
    const std::string suffix = "-" + std::to_string(::getpid());
    std::vector<fs::path> made;
    for (const fs::directory_entry& e : fs::directory_iterator(fs::temp_directory_path())) {
      const std::string name = e.path().filename().string();
      if (name.starts_with("seatsim-cli-") && name.ends_with(suffix)) made.push_back(e.path());
    }
    for (const fs::path& dir : made) fs::remove_all(dir);
  }
};
[[maybe_unused]] const ::testing::Environment* const kRemoveTestFolders =
    ::testing::AddGlobalTestEnvironment(new RemoveTestFolders);

const fs::path kData = fs::path(SEATSIM_TEST_DATA_DIR) / "study";
const fs::path kFullFactorial = kData / "cantilever_full_factorial.yaml";

cli_test::Result study(const fs::path& file, const fs::path& out, int workers) {
  return cli_test::run({"study", file.string(), "-o", out.string(), "--workers", std::to_string(workers)}, 120);
}

// A fresh folder `name` holding the cantilever deck and `text` as study.yaml, whose base it is.
fs::path study_file(const std::string& name, const std::string& text) {
  const fs::path dir = cli_test::fresh_dir(name);
  fs::copy_file(kData / "cantilever.yaml", dir / "cantilever.yaml");
  cli_test::write_text(dir / "study.yaml", "base: cantilever.yaml\n" + text);
  return dir / "study.yaml";
}

// study.json of `file` run with 2 workers into its folder's out/ (and stderr, for the progress line).
json run_to_table(const fs::path& file, std::string* err = nullptr) {
  const auto r = study(file, file.parent_path() / "out", 2);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (err) *err = r.err;
  return r.exit_code == 0 ? json::parse(read_text(file.parent_path() / "out/study.json")) : json::object();
}

// One uninterrupted 2-worker run of the full factorial, shared by the tests that compare with it.
const fs::path& reference_run() {
  static const fs::path out = [] {
    const fs::path dir = cli_test::fresh_dir("study-reference") / "out";
    const auto r = study(kFullFactorial, dir, 2);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir;
  }();
  return out;
}

fs::file_time_type written_at(const fs::path& out, const std::string& point) {
  return fs::last_write_time(out / "points" / point / "summary.json");
}

TEST(StudyRun, FullFactorialRecoversTheCantileverClosedFormAndItsQuadraticSurface) {
  const json j = json::parse(read_text(reference_run() / "study.json"));
  ASSERT_EQ(j["points"].size(), 9u);
  EXPECT_EQ(j["counts"]["failed"], 0);
  const double P = 10.0, L = 0.5;
  for (const json& p : j["points"]) {
    const double E = std::stod(p["factors"]["E"].get<std::string>()) * 1e9;  // "190 GPa"
    const double I = std::stod(p["factors"]["I"].get<std::string>());
    const double closed_form = P * L * L * L / (3.0 * E * I);
    ASSERT_TRUE(p["responses"]["tip"].is_number()) << p.dump();
    // Hermite beams are exact for a tip load; 1e-6: the seat solve's tolerance
    // (tests/samples/fe_cami_run_test.cpp) and the channels' 10 significant digits.
    EXPECT_NEAR(p["responses"]["tip"].get<double>(), closed_form, 1e-6 * closed_form) << p["factors"].dump();
  }
  EXPECT_GT(j["response_surfaces"]["tip"]["r2"].get<double>(), 0.999);
  EXPECT_LT(j["response_surfaces"]["tip"]["r2"].get<double>(), 1.0) << "PL³/3EI is not a quadratic: a fit cannot be exact";
  const std::string csv = read_text(reference_run() / "study.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "index,E,I,status,tip,steps");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
}

TEST(StudyRun, WritesTheStudyReportAndReportOnlyRewritesItWithoutRunning) {
  const fs::path out = reference_run();
  ASSERT_TRUE(fs::exists(out / "study.pdf"));
  const std::string html = read_text(out / "study.html");
  for (int i = 0; i < 9; ++i)
    EXPECT_NE(html.find("<td class=\"\">" + std::to_string(i) + "</td>"), std::string::npos) << i;
  EXPECT_NE(html.find("tip: R² = 0.99"), std::string::npos);
  const auto before = written_at(out, "0004");
  fs::remove(out / "study.pdf");
  const auto r = cli_test::run({"study", kFullFactorial.string(), "-o", out.string(), "--report-only"}, 120);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "study.pdf"));
  EXPECT_EQ(written_at(out, "0004"), before) << "--report-only ran a point";
  const fs::path empty = cli_test::fresh_dir("study-report-only-empty") / "out";
  const auto none = cli_test::run({"study", kFullFactorial.string(), "-o", empty.string(), "--report-only"}, 60);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("holds no study (no design.json); run the study first"), std::string::npos) << none.err;
}

TEST(StudyRun, OneWorkerGivesTheSameTableAsTwo) {
  const fs::path out = cli_test::fresh_dir("study-one-worker") / "out";
  ASSERT_EQ(study(kFullFactorial, out, 1).exit_code, 0);
  EXPECT_EQ(read_text(out / "study.json"), read_text(reference_run() / "study.json"));
  EXPECT_EQ(read_text(out / "study.csv"), read_text(reference_run() / "study.csv"));
}

TEST(StudyRun, ResumeRunsOnlyThePointsWithoutARecord) {
  const fs::path out = cli_test::fresh_dir("study-resume") / "out";
  ASSERT_EQ(study(kFullFactorial, out, 2).exit_code, 0);
  const auto kept = written_at(out, "0004");
  for (const char* point : {"0002", "0007"}) {
    fs::remove_all(out / "points" / point);
    fs::remove(out / "points" / (std::string(point) + ".json"));
  }
  fs::remove(out / "study.json");
  ASSERT_EQ(study(kFullFactorial, out, 2).exit_code, 0);
  EXPECT_EQ(written_at(out, "0004"), kept) << "a finished point was run again";
  EXPECT_TRUE(fs::exists(out / "points/0002/summary.json"));
  EXPECT_EQ(read_text(out / "study.json"), read_text(reference_run() / "study.json"));
}

// Stops a 1-worker study with `signal` once three points are finished, then resumes it with 2.
void interrupt_and_resume(int signal, const std::string& name) {
  const fs::path out = cli_test::fresh_dir(name) / "out";
  cli_test::Process p({"study", kFullFactorial.string(), "-o", out.string(), "--workers", "1"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "points/0002.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(p.pid(), signal);
  const auto stopped = p.wait(60);
  if (signal == SIGKILL) EXPECT_EQ(stopped.signal, SIGKILL);
  else EXPECT_EQ(stopped.exit_code, 128 + signal) << stopped.err;
  EXPECT_FALSE(fs::exists(out / "study.json"));
  std::vector<std::pair<std::string, fs::file_time_type>> finished;
  for (int i = 0; i < 9; ++i) {
    const std::string point = "000" + std::to_string(i);
    if (fs::exists(out / "points" / (point + ".json"))) finished.emplace_back(point, written_at(out, point));
  }
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 9u) << "the study ended before it was interrupted: nothing to resume";
  ASSERT_EQ(study(kFullFactorial, out, 2).exit_code, 0);
  for (const auto& [point, at] : finished) EXPECT_EQ(written_at(out, point), at) << point << " was run twice";
  EXPECT_EQ(read_text(out / "study.json"), read_text(reference_run() / "study.json"));
}

TEST(StudyRun, AStudyStoppedBySigtermContinuesWhereItStopped) { interrupt_and_resume(SIGTERM, "study-sigterm"); }

// Killed outright, the study cannot stop its running point; the point is stopped by
// PR_SET_PDEATHSIG and run again by the resumed study.
TEST(StudyRun, AKilledStudyContinuesWhereItStopped) { interrupt_and_resume(SIGKILL, "study-sigkill"); }

TEST(StudyRun, MonteCarloReportsMeanSdAndQuantiles) {
  const fs::path file = study_file("study-monte-carlo",
             "factors:\n"
             "  - {key: seat.materials.0.E, name: E, normal: {mean: 2.0e11, sd: 1.0e10}}\n"
             "  - {key: seat.sections.0.Iz, name: I, uniform: {lo: 5.8e-8, hi: 6.2e-8}}\n"
             "design: {type: monte_carlo, points: 12, seed: 42}\n"
             "responses:\n"
             "  - {name: tip, channel: seat.node.n5.displacement.x, measure: peak}\n");
  const json j = run_to_table(file);
  ASSERT_EQ(j["points"].size(), 12u);
  std::vector<double> tips;
  for (const json& p : j["points"]) {
    const double E = std::stod(p["factors"]["E"].get<std::string>());
    const double I = std::stod(p["factors"]["I"].get<std::string>());
    EXPECT_GE(I, 5.8e-8);
    EXPECT_LT(I, 6.2e-8);
    tips.push_back(p["responses"]["tip"].get<double>());
    EXPECT_NEAR(tips.back(), 1.25 / (3 * E * I), 1e-6 * tips.back());
  }
  const sim::study::Statistics expected = sim::study::statistics_of(tips);
  const json& s = j["statistics"]["tip"];
  EXPECT_EQ(s["n"], 12);
  EXPECT_DOUBLE_EQ(s["mean"].get<double>(), expected.mean);
  EXPECT_DOUBLE_EQ(s["sd"].get<double>(), expected.sd);
  EXPECT_DOUBLE_EQ(s["q05"].get<double>(), expected.q05);
  EXPECT_DOUBLE_EQ(s["q95"].get<double>(), expected.q95);
  EXPECT_GT(s["sd"].get<double>(), 0.0);
  EXPECT_LT(s["q05"].get<double>(), s["mean"].get<double>());
  EXPECT_GT(s["q95"].get<double>(), s["mean"].get<double>());
}

TEST(StudyRun, APointWhoseDeckIsRefusedIsRecordedAndTheStudyGoesOn) {
  const fs::path file = study_file("study-refused-point",
             "factors:\n"
             "  - {key: seat.materials.0.E, levels: [200 GPa, -1 GPa, 210 GPa]}\n"
             "design: {type: full_factorial}\n"
             "responses:\n"
             "  - {name: tip, channel: seat.node.n5.displacement.x, measure: final}\n");
  std::string err;
  const json j = run_to_table(file, &err);
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["counts"]["failed"], 1);
  const json& refused = j["points"][1];
  EXPECT_EQ(refused["status"], "invalid");
  EXPECT_EQ(refused["exit_code"], 2);
  EXPECT_NE(refused["message"].get<std::string>().find("--set: seat.materials[0].E: expected a stress > 0"), std::string::npos)
      << refused["message"];
  EXPECT_TRUE(refused["responses"]["tip"].is_null());
  EXPECT_EQ(j["points"][2]["status"], "ok");
  EXPECT_NE(err.find("3/3 points, 1 failed"), std::string::npos) << err;
  const std::string html = read_text(file.parent_path() / "out/study.html");
  EXPECT_NE(html.find(R"(<tr class="fail-row"><td class="">1</td><td class="">-1 GPa</td><td class="fail">invalid</td>)"),
            std::string::npos);
  EXPECT_NE(html.find("Point 1 invalid (exit 2): "), std::string::npos);
}

TEST(StudyRun, ABadStudyFileIsExitTwoNamingTheKey) {
  const fs::path file = study_file("study-bad-file",
             "factors:\n"
             "  - {key: seat.materials.0.E, range: [190, 210]}\n"
             "design: {type: full_factorial}\n"
             "responses: [{name: tip, channel: x}]\n");
  const auto r = study(file, file.parent_path() / "out", 1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("study.yaml:3:5: factors[0]: a factor of a full_factorial design needs levels"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file.parent_path() / "out"));
}

}  // namespace
