// Tests `seatsim run/check --set` (app/set_option.cpp, sim/deck/overrides.cpp): a run with an
// override gives the same channels and summary as a run of the deck edited to say the same, its
// deck hash tells it from the plain deck, and a bad path or value is exit 2 naming it, with no
// output written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::run;

const fs::path kCantilever = fs::path(SEATSIM_SOURCE_DIR) / "tests/data/samples/seat_only_cantilever_tip.yaml";

// summary.json without what differs between any two runs (wall time) or between an edited file
// and an override of it (the deck hash).
nlohmann::json comparable_summary(const fs::path& out) {
  nlohmann::json j = nlohmann::json::parse(read_text(out / "summary.json"));
  j.erase("wall_time_s");
  j["deck"].erase("hash");
  return j;
}

TEST(SetOption, RunEqualsARunOfTheEditedDeck) {
  const fs::path dir = fresh_dir("set-equal");
  std::string text = read_text(kCantilever);
  text.replace(text.find("E: 200 GPa"), 10, "E: 70 GPa");
  cli_test::write_text(dir / "edited" / kCantilever.filename(), text);
  const std::vector<std::string> quick = {"-q", "--no-frames", "--no-report"};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), quick.begin(), quick.end());
    return args;
  };
  ASSERT_EQ(run(with({"run", (dir / "edited" / kCantilever.filename()).string(), "-o", (dir / "edited_out").string()})).exit_code, 0);
  const auto set = run(with({"run", kCantilever.string(), "--set", "seat.materials.0.E=70 GPa", "-o", (dir / "set_out").string()}));
  ASSERT_EQ(set.exit_code, 0) << set.err;
  ASSERT_EQ(run(with({"run", kCantilever.string(), "-o", (dir / "plain_out").string()})).exit_code, 0);

  ASSERT_EQ(cli_test::files_below(dir / "set_out"), cli_test::files_below(dir / "edited_out"));
  for (const std::string& f : cli_test::files_below(dir / "set_out/channels"))
    EXPECT_EQ(read_text(dir / "set_out/channels" / f), read_text(dir / "edited_out/channels" / f)) << f;
  EXPECT_EQ(comparable_summary(dir / "set_out"), comparable_summary(dir / "edited_out"));
  EXPECT_NE(read_text(dir / "set_out/channels/seat.csv"), read_text(dir / "plain_out/channels/seat.csv"))
      << "the override changed nothing";
  const auto hash = [&](const char* out) {
    return nlohmann::json::parse(read_text(dir / out / "summary.json"))["deck"]["hash"].get<std::string>();
  };
  EXPECT_NE(hash("set_out"), hash("plain_out")) << "the hash must tell an overridden deck from its file";
  fs::remove_all(dir);
}

TEST(SetOption, BadPathOrValueIsExitTwoNamingItAndWritesNothing) {
  const fs::path dir = fresh_dir("set-bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"seat.materials.0.E=soft", "--set: seat.materials[0].E: expected a stress"},
      {"seat.materials.0.E=3 kg", "--set: seat.materials[0].E: expected a stress, found '3 kg', which is a mass"},
      {"seat.materails.0.E=1", "--set: seat.materails[0].E: unknown key 'materails' in seat"},
      {"seat.materials.4.E=1", "--set: seat.materials[4].E: no element 4: 'seat.materials' has 1"},
      {"solver.t_end", "--set: expected key.path=value, found 'solver.t_end'"},
  };
  for (const auto& [assignment, message] : cases) {
    for (const char* command : {"check", "run"}) {
      std::vector<std::string> args = {command, kCantilever.string(), "--set", assignment};
      if (std::string(command) == "run") args.insert(args.end(), {"-o", (dir / "out").string()});
      const auto r = run(args);
      EXPECT_EQ(r.exit_code, 2) << command << " " << assignment;
      EXPECT_NE(r.err.find(message), std::string::npos) << command << " " << assignment << ": " << r.err;
      EXPECT_FALSE(fs::exists(dir / "out")) << command << " " << assignment;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
