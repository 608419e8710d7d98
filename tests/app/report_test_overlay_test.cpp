// `seatsim report OUT --test FILE [--map MAPFILE]` (issue 18 item 2): a test overlaid on a
// finished run without solving again gives the report that `run` gives with the same mapping in
// the deck; a mapping that does not fit is refused (exit 2) and leaves the run as it was.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

#include "sim/core/sha256.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::write_text;

const fs::path kDeckData = fs::path(SEATSIM_TEST_DATA_DIR) / "deck";

// A lab-style test file (ms, g, kN) that overlaps the 0.2 s run.
const char* const kTestCsv =
    "time [ms],head_x [g],belt [kN]\n"
    "0,0,0\n"
    "20,-8,1.0\n"
    "50,-20,4.0\n"
    "80,-12,6.5\n"
    "120,-4,3.0\n"
    "160,0,0.5\n"
    "200,0,0\n";

const char* const kMapping =
    "      - {test: head_x, sim: center.head.accel.x}\n"
    "      - {test: belt, sim: belt.lap.lap.force}\n";

// The loader's base deck in `dir` (with test.csv), mapping the test in the deck or not.
fs::path make_case(const std::string& name, bool mapped) {
  const fs::path dir = fresh_dir("report-test-" + name);
  fs::copy_file(kDeckData / "two_link.yaml", dir / "two_link.yaml");
  write_text(dir / "test.csv", kTestCsv);
  write_text(dir / "map.yaml", std::string("channels:\n") + kMapping);
  std::string deck = read_text(kDeckData / "base.yaml");
  if (mapped) deck += std::string("test_data:\n  - file: test.csv\n    channels:\n") + kMapping;
  write_text(dir / "deck.yaml", deck);
  return dir;
}

cli_test::Result run_case(const fs::path& dir) {
  return cli_test::run({"run", (dir / "deck.yaml").string(), "-o", (dir / "out").string(), "-q", "--no-frames"}, 120.0);
}

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(read_text(dir / "out" / "summary.json")); }

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
}

// report.html with run `from`'s deck hash written as `to`'s (the decks differ by their test_data)
// and the note on skipped frames as `report OUT` writes it (`run --no-frames` says "not
// requested"; a rebuilt report cannot tell why there are none, with or without --test).
std::string report_html(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string html = read_text(dir / "out" / "report.html");
  replace_all(html, from, to);
  replace_all(html, "frames and contact sheets not requested", "frames were not rendered (no OSMesa or --no-frames)");
  return html;
}

TEST(ReportTest, AddedToAFinishedRunGivesTheReportOfARunWithTheMappingInItsDeck) {
  const fs::path in_deck = make_case("deck", true), later = make_case("later", false);
  ASSERT_EQ(run_case(in_deck).exit_code, 0) << run_case(in_deck).err;
  const cli_test::Result plain = run_case(later);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_TRUE(summary(later)["correlation"].empty());
  const cli_test::Result r = cli_test::run({"report", (later / "out").string(), "--test", (later / "test.csv").string(),
                                            "--map", (later / "map.yaml").string(), "-q"}, 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = summary(in_deck), b = summary(later);
  ASSERT_EQ(a["correlation"].size(), 2u);
  EXPECT_EQ(a["correlation"], b["correlation"]);
  EXPECT_FALSE(a["correlation"][0]["rating"].is_null());
  const std::string hash_a = a["deck"]["hash"], hash_b = b["deck"]["hash"];
  EXPECT_EQ(report_html(in_deck, hash_a, hash_b), report_html(later, hash_b, hash_b));
  EXPECT_NE(read_text(later / "out" / "report.html").find("belt.lap.lap.force</td><td class=\"\">belt</td>"), std::string::npos);
  // Kept for later reports: `report OUT` again gives the same overlay.
  ASSERT_EQ(cli_test::run({"report", (later / "out").string(), "-q"}, 60.0).exit_code, 0);
  EXPECT_EQ(summary(later)["correlation"], a["correlation"]);
}

TEST(ReportTest, WithoutMapTheRunsOwnMappingIsReusedAndWithoutOneAMapIsAskedFor) {
  const fs::path dir = make_case("reuse", true);
  ASSERT_EQ(run_case(dir).exit_code, 0);
  const nlohmann::json before = summary(dir);
  write_text(dir / "test2.csv", std::regex_replace(std::string(kTestCsv), std::regex("-20,"), "-25,"));
  ASSERT_EQ(cli_test::run({"report", (dir / "out").string(), "--test", (dir / "test2.csv").string(), "-q"}, 60.0).exit_code, 0);
  const nlohmann::json after = summary(dir);
  ASSERT_EQ(after["correlation"].size(), 2u);
  EXPECT_EQ(after["correlation"][0]["source"], "test2.csv");
  EXPECT_NE(after["correlation"][0]["rating"]["Z"], before["correlation"][0]["rating"]["Z"]);  // the new file was rated
  EXPECT_EQ(after["correlation"][1]["rating"], before["correlation"][1]["rating"]);             // belt: the same data

  const fs::path none = make_case("nomap", false);
  ASSERT_EQ(run_case(none).exit_code, 0);
  const cli_test::Result r = cli_test::run({"report", (none / "out").string(), "--test", (none / "test.csv").string()}, 60.0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(test\.csv: --map: expected a mapping file)"))) << r.err;
}

TEST(ReportTest, AMappingThatDoesNotFitIsRefusedAndTheRunIsLeftAsItWas) {
  const fs::path dir = make_case("refused", false);
  ASSERT_EQ(run_case(dir).exit_code, 0);
  const std::string recording = read_text(dir / "out" / "recording.json"), html = read_text(dir / "out" / "report.html");
  write_text(dir / "bad.yaml", "channels:\n  - {test: head_x, sim: belt.lap.lap.force}\n");
  const cli_test::Result r = cli_test::run({"report", (dir / "out").string(), "--test", (dir / "test.csv").string(),
                                            "--map", (dir / "bad.yaml").string()}, 60.0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(bad\.yaml:2:\d+: channels\[0\]\.sim: expected a channel of the test )"
                                                  R"(channel's quantity, acceleration)"))) << r.err;
  EXPECT_EQ(read_text(dir / "out" / "recording.json"), recording);
  EXPECT_EQ(read_text(dir / "out" / "report.html"), html);
  EXPECT_FALSE(fs::exists(dir / "out" / ".incomplete"));
  write_text(dir / "typo.yaml", "channel:\n  - {test: head_x, sim: center.head.accel.x}\n");
  const cli_test::Result t = cli_test::run({"report", (dir / "out").string(), "--test", (dir / "test.csv").string(),
                                            "--map", (dir / "typo.yaml").string()}, 60.0);
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_TRUE(std::regex_search(t.err, std::regex(R"(typo\.yaml:1:\d+: .*channel)"))) << t.err;
}

// The validation metrics, thresholds from the deck, provenance (the test file's SHA-256, how
// each rating was formed) in summary.json, junit.xml and the report (issue 18 items 4 and 5).
TEST(ReportTest, TheComparisonCarriesItsMetricsVerdictsAndProvenance) {
  const fs::path dir = make_case("metrics", false);
  write_text(dir / "deck.yaml", read_text(dir / "deck.yaml") +
                                    "test_data:\n  - file: test.csv\n    validation: {min_rating: 0, max_peak_time_difference: 1 s, "
                                    "corridor: 1000 %}\n    channels:\n" + kMapping);
  const cli_test::Result r = run_case(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = summary(dir);
  const std::string hash = sim::sha256_of_file(dir / "test.csv");
  ASSERT_EQ(s["correlation"].size(), 2u);
  for (const nlohmann::json& c : s["correlation"]) {
    EXPECT_EQ(c["source_sha256"], hash);
    for (const char* k : {"Z", "EP", "EM", "ES", "R", "grade", "t_start_s", "t_end_s", "step_s", "max_shift_s"})
      EXPECT_TRUE(c["rating"].contains(k)) << k;
    EXPECT_DOUBLE_EQ(c["rating"]["step_s"].get<double>(), 1e-4);  // the overlay's step: the run's channel interval
    for (const char* k : {"M", "P", "C"}) EXPECT_TRUE(c["sprague_geers"][k].is_number()) << k;
    EXPECT_EQ(c["thresholds"]["min_rating"], 0.0);
    EXPECT_EQ(c["thresholds"]["max_sg_phase"], 0.4);  // the default stays
    EXPECT_DOUBLE_EQ(c["thresholds"]["corridor"].get<double>(), 10.0);
    ASSERT_EQ(c["checks"].size(), 5u);  // R, SG M, SG P, peak time, corridor
    EXPECT_EQ(c["checks"][0]["status"], "pass");  // R > 0
  }
  EXPECT_TRUE(s["validation"]["verdict"] == "pass" || s["validation"]["verdict"] == "fail");
  const std::string junit = read_text(dir / "out" / "junit.xml");
  EXPECT_NE(junit.find("<testsuite name=\"validation\" tests=\"10\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("classname=\"seatsim.validation.belt.lap.lap.force\" name=\"SG P\""), std::string::npos);
  const std::string html = read_text(dir / "out" / "report.html");
  EXPECT_NE(html.find(hash), std::string::npos);
  EXPECT_NE(html.find("Validation metrics and verdict per channel"), std::string::npos);
}

}  // namespace
