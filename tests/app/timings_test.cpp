// Tests `seatsim run --timings` (app/stage_timings.h): it prints every stage's wall time on
// stderr, and the output folder holds the same files with the same bytes as without it (the
// wall time summary.json has always carried aside).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::run;

const fs::path kDeck = fs::path(SEATSIM_SOURCE_DIR) / "tests/data/solver/somta50_free.yaml";

// A short free flight with its animation and report, into out.
cli_test::Result run_deck(const fs::path& out, bool timings) {
  std::vector<std::string> args = {"run", kDeck.string(), "-o", out.string(), "--no-frames", "--set", "solver.t_end=0.02",
                                   "--set", "output.animation=true", "--set", "output.report=true"};
  if (timings) args.push_back("--timings");
  return run(args, 300.0);
}

TEST(Timings, PrintsEveryStageAndLeavesTheOutputsAsTheyWere) {
  const fs::path dir = fresh_dir("timings");
  const cli_test::Result plain = run_deck(dir / "plain", false);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const cli_test::Result timed = run_deck(dir / "timed", true);
  ASSERT_EQ(timed.exit_code, 0) << timed.err;

  const std::string heading = "seatsim: timings (wall, steady clock):";
  EXPECT_EQ(plain.err.find(heading), std::string::npos) << "printed without --timings";
  EXPECT_NE(timed.err.find(heading), std::string::npos) << timed.err;
  for (const char* stage : {"read deck", "solve", "channels and criteria", "animation.glb", "frames", "films", "report", "total"})
    EXPECT_NE(timed.err.find("  " + std::string(stage) + " "), std::string::npos) << stage << " missing in\n" << timed.err;
  EXPECT_EQ(timed.out, plain.out);

  const std::vector<std::string> files = cli_test::files_below(dir / "plain");
  ASSERT_EQ(cli_test::files_below(dir / "timed"), files);
  for (const std::string& f : files) {
    if (f == "summary.json") continue;  // below, without its wall time
    EXPECT_EQ(read_text(dir / "timed" / f), read_text(dir / "plain" / f)) << f;
  }
  auto summary = [&](const char* run_dir) {
    nlohmann::json j = nlohmann::json::parse(read_text(dir / run_dir / "summary.json"));
    j.erase("wall_time_s");
    return j;
  };
  EXPECT_EQ(summary("timed"), summary("plain"));
  fs::remove_all(dir);
}

}  // namespace
