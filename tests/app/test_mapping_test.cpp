// `seatsim check` and `seatsim run` on a deck's test_data mapping (issue 18 item 2): the test file
// must parse, every mapped channel must exist on both sides and be the same quantity (units of
// one dimension convert: g and m/s^2, kN and N, ms and s). A broken mapping is exit 2 at its file,
// line and key, and run writes nothing.
#include <gtest/gtest.h>

#include <regex>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::write_text;

const fs::path kDeckData = fs::path(SEATSIM_TEST_DATA_DIR) / "deck";

// A test file in lab units: time in ms, head acceleration in g, belt force in kN, one column
// in SI and one without a unit.
const char* const kTestCsv =
    "time [ms],head_x [g],head_x_si [m/s^2],belt [kN],bare\n"
    "0,0,0,0,0\n"
    "50,10,98.0665,2.5,1\n"
    "100,0,0,0,0\n"
    "150,-2,-19.6133,0.5,0\n"
    "200,0,0,0,0\n";

// The loader's base deck (and its occupant) in a fresh folder, with test.csv and a test_data
// entry mapping `test` onto `sim`.
fs::path deck_mapping(const std::string& name, const std::string& test, const std::string& sim,
                      const std::string& csv = kTestCsv) {
  const fs::path dir = fresh_dir("map-" + name);
  fs::copy_file(kDeckData / "two_link.yaml", dir / "two_link.yaml");
  write_text(dir / "test.csv", csv);
  write_text(dir / "deck.yaml", read_text(kDeckData / "base.yaml") + "test_data:\n  - file: test.csv\n    channels:\n" +
                                    "      - {test: " + test + ", sim: " + sim + "}\n");
  return dir;
}

// The line of the mapping in the deck above (base.yaml's lines, then test_data, file, channels).
int mapping_line() {
  const std::string base = read_text(kDeckData / "base.yaml");
  return static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 4;
}

void expect_refused(const fs::path& dir, const std::string& pattern) {
  SCOPED_TRACE(dir.string());
  const cli_test::Result check = cli_test::run({"check", (dir / "deck.yaml").string()}, 20.0);
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_TRUE(std::regex_search(check.err, std::regex(pattern))) << "check said: " << check.err;
  const fs::path out = dir / "out";
  const cli_test::Result run = cli_test::run({"run", (dir / "deck.yaml").string(), "-o", out.string(), "-q"}, 20.0);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(std::regex_search(run.err, std::regex(pattern))) << "run said: " << run.err;
  EXPECT_FALSE(fs::exists(out)) << "run wrote into OUT though the mapping was refused";
}

const std::string kAt = "deck\\.yaml:" + std::to_string(mapping_line()) + ":\\d+: test_data\\[0\\]\\.channels\\[0\\]";

TEST(TestMapping, ATestChannelTheFileLacksIsRefusedAtItsKey) {
  expect_refused(deck_mapping("notest", "head_y", "center.head.accel.x"),
                 kAt + R"(\.test: expected a channel of test\.csv, found 'head_y' \(the file holds: head_x, head_x_si, belt, bare\))");
}

TEST(TestMapping, ASimulatedChannelTheModelLacksIsRefusedAtItsKey) {
  expect_refused(deck_mapping("nosim", "head_x", "center.head.accel.q"),
                 kAt + R"(\.sim: expected a simulated channel, found 'center\.head\.accel\.q')");
}

TEST(TestMapping, AnAccelerationInGOnABeltForceIsRefused) {
  expect_refused(deck_mapping("units", "head_x", "belt.lap.lap.force"),
                 kAt + R"(\.sim: expected a channel of the test channel's quantity, acceleration \(m/s\^2\) \('head_x' in )"
                       R"(test\.csv\), found 'belt\.lap\.lap\.force', force \(N\))");
}

TEST(TestMapping, AForceInKnOnAnAccelerationIsRefused) {
  expect_refused(deck_mapping("units2", "belt", "center.head.accel.x"),
                 kAt + R"(\.sim: .*force \(N\) \('belt' in test\.csv\), found 'center\.head\.accel\.x', acceleration)");
}

TEST(TestMapping, AColumnWithoutUnitIsRefusedAndAskedForOne) {
  expect_refused(deck_mapping("bare", "bare", "belt.lap.lap.force"),
                 kAt + R"(\.test: expected a test channel in force \(N\) .*found 'bare' without a unit in test\.csv)");
}

TEST(TestMapping, AFileThatDoesNotParseIsRefusedAtItsLine) {
  expect_refused(deck_mapping("badcsv", "head_x", "center.head.accel.x", "time [ms],head_x [g]\n0,0\n1,x\n"),
                 R"(test\.csv:3:2: head_x: 'x' is not a number)");
}

TEST(TestMapping, UnitsOfOneDimensionAreAcceptedAndConverted) {
  for (const auto& [test, sim] : {std::pair{"head_x", "center.head.accel.x"}, {"head_x_si", "center.head.accel.x"},
                                  {"belt", "belt.lap.lap.force"}}) {
    const fs::path dir = deck_mapping(std::string("ok-") + test, test, sim);
    const cli_test::Result check = cli_test::run({"check", (dir / "deck.yaml").string()}, 20.0);
    EXPECT_EQ(check.exit_code, 0) << test << ": " << check.err;
  }
}

}  // namespace
