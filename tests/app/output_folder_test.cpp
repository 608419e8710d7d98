// Tests app/output_folder.cpp and app/interrupt.cpp through the seatsim executable: OUT is checked
// before the solve, a run owns its OUT (an earlier run's files go, others' files are refused or
// kept with --force, the report lists only its own frames), and an interrupted or killed run
// leaves a folder that says so and no temporary file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::files_below;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::write_text;

const fs::path kDeckData = fs::path(SEATSIM_TEST_DATA_DIR) / "deck";

// The deck loader's base case in its own folder, its view and end time set.
fs::path small_deck(const fs::path& dir, const std::string& view, const std::string& t_end = "0.2") {
  fs::copy_file(kDeckData / "two_link.yaml", dir / "two_link.yaml", fs::copy_options::overwrite_existing);
  std::string text = read_text(kDeckData / "base.yaml");
  text.replace(text.find("{name: side, preset: left}"), 26, "{name: " + view + ", preset: left, width: 160, height: 120}");
  text.replace(text.find("t_end: 0.2"), 10, "t_end: " + t_end);
  const fs::path deck = dir / ("deck-" + view + ".yaml");
  write_text(deck, text);
  return deck;
}

bool has_temporaries(const fs::path& out) {
  for (const std::string& f : files_below(out))
    if (f.find(".tmp-") != std::string::npos) return true;
  return false;
}

nlohmann::json manifest(const fs::path& out) { return nlohmann::json::parse(read_text(out / "manifest.json")); }

TEST(OutputFolder, RefusedBeforeTheSolveWhenItCannotBeOne) {
  const fs::path dir = fresh_dir("badout");
  const std::string deck = small_deck(dir, "side").string();
  write_text(dir / "a-file", "x");
  for (const std::string& out : {std::string(""), (dir / "a-file").string(), std::string("/dev/null"), std::string("/proc"),
                                 (dir / "a-file" / "below").string()}) {
    SCOPED_TRACE("-o '" + out + "'");
    const cli_test::Result r = cli_test::run({"run", deck, "-o", out, "-q"}, 30.0);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("simulated"), std::string::npos) << "the solve ran before OUT was checked";
  }
  EXPECT_EQ(files_below(dir).size(), 3u) << "nothing written beside the deck";
}

TEST(OutputFolder, ASecondRunReplacesTheFirstOnesFiles) {
  const fs::path dir = fresh_dir("tworuns");
  const fs::path out = dir / "out";
  ASSERT_EQ(cli_test::run({"run", small_deck(dir, "first").string(), "-o", out.string(), "-q"}).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "manifest.json"));
  ASSERT_EQ(cli_test::run({"run", small_deck(dir, "second").string(), "-o", out.string(), "-q"}).exit_code, 0);
  for (const std::string& f : files_below(out)) EXPECT_EQ(f.find("first"), std::string::npos) << f << " is the first run's";
  const nlohmann::json m = manifest(out);  // kept: a range-for over a temporary's member would dangle
  for (const auto& f : m["files"]) EXPECT_EQ(f.get<std::string>().find("first"), std::string::npos);
  EXPECT_TRUE(m["kept"].empty());
  if (fs::exists(out / "frames" / "second")) {  // built with OSMesa
    const std::string html = read_text(out / "report.html");
    EXPECT_EQ(html.find("frame_first_"), std::string::npos);
    EXPECT_NE(html.find("frame_second_"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
  EXPECT_FALSE(has_temporaries(out));
}

TEST(OutputFolder, FilesOfOthersAreRefusedOrKeptWithForce) {
  const fs::path dir = fresh_dir("others");
  const fs::path out = dir / "out";
  write_text(out / "notes.txt", "mine");
  write_text(out / "frames" / "side" / "frame_0000.png", "not a frame");
  const std::string deck = small_deck(dir, "side").string();
  cli_test::Result r = cli_test::run({"run", deck, "-o", out.string(), "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("2 file(s) that seatsim did not write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  r = cli_test::run({"run", deck, "-o", out.string(), "-q", "--force"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(out / "notes.txt"), "mine");
  const nlohmann::json m = manifest(out);
  EXPECT_EQ(m["kept"], nlohmann::json::array({"frames/side/frame_0000.png", "notes.txt"}));
  // The next run knows them from the manifest: it replaces its own files and keeps theirs.
  ASSERT_EQ(cli_test::run({"run", deck, "-o", out.string(), "-q"}).exit_code, 0);
  EXPECT_EQ(read_text(out / "notes.txt"), "mine");
}

TEST(OutputFolder, ACompareNeverWritesIntoARunItCompares) {
  const fs::path dir = fresh_dir("compare");
  const fs::path out = dir / "out";
  const std::string deck = small_deck(dir, "side").string();
  ASSERT_EQ(cli_test::run({"run", deck, "-o", out.string(), "-q", "--no-frames"}).exit_code, 0);
  const std::vector<std::string> before = files_below(out);
  const cli_test::Result r = cli_test::run({"compare", out.string(), out.string(), "-o", (dir / "." / "out").string(), "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is the folder of a compared run"), std::string::npos) << r.err;
  EXPECT_EQ(files_below(out), before);
  EXPECT_EQ(cli_test::run({"compare", out.string(), out.string(), "-o", (dir / "cmp").string(), "-q"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "cmp" / "manifest.json"));
}

TEST(OutputFolder, TemporariesOfAKilledRunAreSwept) {
  const fs::path dir = fresh_dir("sweep");
  const fs::path out = dir / "out";
  const std::string deck = small_deck(dir, "side").string();
  ASSERT_EQ(cli_test::run({"run", deck, "-o", out.string(), "-q", "--no-frames"}).exit_code, 0);
  write_text(out / "channels" / "center_accel.csv.tmp-99999", "half");
  ASSERT_EQ(cli_test::run({"run", deck, "-o", out.string(), "-q", "--no-frames"}).exit_code, 0);
  EXPECT_FALSE(has_temporaries(out));
}

TEST(Interrupt, SigtermStopsTheRunAndKeepsWhatItComputed) {
  const fs::path dir = fresh_dir("sigterm");
  const fs::path out = dir / "out";
  cli_test::Process p({"run", small_deck(dir, "side", "40").string(), "-o", out.string(), "-q"});
  // Wait until the solve runs (the folder is claimed), then stop it.
  for (int i = 0; i < 200 && !fs::exists(out / ".incomplete"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(p.pid(), SIGTERM);
  const cli_test::Result r = p.wait(30.0);
  ASSERT_FALSE(r.timed_out) << "did not stop promptly";
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["run"]["completed"], false);
  EXPECT_EQ(summary["run"]["interrupted"], true);
  EXPECT_NE(summary["run"]["reason"].get<std::string>().find("SIGTERM"), std::string::npos) << summary["run"];
  EXPECT_LT(summary["run"]["t_end_s"].get<double>(), 40.0);
  EXPECT_TRUE(fs::exists(out / "recording.json"));
  EXPECT_FALSE(has_temporaries(out));
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
  const std::string junit = read_text(out / "junit.xml");
  EXPECT_NE(junit.find("type=\"interrupted\""), std::string::npos);
  // What it kept is a finished folder: its report can be built and says it was interrupted.
  const cli_test::Result report = cli_test::run({"report", out.string(), "-q"});
  EXPECT_EQ(report.exit_code, 0) << report.err;
}

TEST(Interrupt, AKilledRunIsMarkedAndReportAndRenderRefuseIt) {
  const fs::path dir = fresh_dir("sigkill");
  const fs::path out = dir / "out";
  const std::string deck = small_deck(dir, "side", "40").string();
  cli_test::Process p({"run", deck, "-o", out.string(), "-q"});
  for (int i = 0; i < 200 && !fs::exists(out / ".incomplete"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(p.pid(), SIGKILL);
  (void)p.wait(30.0);
  ASSERT_TRUE(fs::exists(out / ".incomplete"));
  write_text(out / "recording.json", "{}");  // as if it had got that far
  for (const char* command : {"report", "render"}) {
    const cli_test::Result r = cli_test::run({command, out.string(), "-q"});
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("did not finish"), std::string::npos) << r.err;
  }
  // A new run into it replaces everything the killed one wrote.
  ASSERT_EQ(cli_test::run({"run", small_deck(dir, "side").string(), "-o", out.string(), "-q", "--no-frames"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
  EXPECT_TRUE(manifest(out)["kept"].empty());
}

}  // namespace
