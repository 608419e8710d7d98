// `seatsim export OUT --iso-mme DIR` (issue 18 item 6): a finished run written as an ISO-MME test
// per ISO/TS 13499 reads back with `seatsim criteria` to the run's own criteria; its channel codes
// follow ISO/TS 13499; bad arguments exit 2 and write nothing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::write_text;

const fs::path kDeckData = fs::path(SEATSIM_TEST_DATA_DIR) / "deck";

// The loader's base deck (two-link occupant, lap belt, 0.2 s) run once for every test here.
const fs::path& finished_run() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("export-isomme");
    fs::copy_file(kDeckData / "two_link.yaml", d / "two_link.yaml");
    fs::copy_file(kDeckData / "base.yaml", d / "deck.yaml");
    const cli_test::Result r =
        cli_test::run({"run", (d / "deck.yaml").string(), "-o", (d / "out").string(), "-q", "--no-frames"}, 120.0);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// "Name :value" of an ISO-MME header.
std::string field(const fs::path& file, const std::string& name) {
  for (const std::string& line : lines_of(read_text(file)))
    if (line.rfind(name + " :", 0) == 0) return line.substr(name.size() + 2);
  return "(no " + name + ")";
}

TEST(ExportIsoMme, WritesTheTestChannelListAndOneFilePerChannelWithIsoCodes) {
  const fs::path out = finished_run() / "out", dir = finished_run() / "iso-codes";
  fs::remove_all(dir);
  const cli_test::Result r = cli_test::run({"export", out.string(), "--iso-mme", dir.string()}, 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "out.mme"));
  EXPECT_NE(read_text(dir / "out.mme").find("Simulated channels, not measured"), std::string::npos);
  const fs::path chn = dir / "Channel" / "out.chn";
  const int count = std::stoi(field(chn, "Number of channels"));
  ASSERT_GE(count, 5);
  // ISO/TS 13499: test object, position, main location (4), fine locations 1-3 (6), dimension (2),
  // direction, filter class.
  const std::regex iso_code("[0-9A-Z]{2}[A-Z]{4}[0-9A-Z]{6}(AC|FO|MO)[XYZR][0ABCD]");
  std::vector<std::string> codes;
  for (int k = 1; k <= count; ++k) {
    char ext[8];
    std::snprintf(ext, sizeof ext, ".%03d", k);
    const fs::path file = dir / "Channel" / (std::string("out") + ext);
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string code = field(file, "Channel code");
    EXPECT_TRUE(std::regex_match(code, iso_code)) << code;
    EXPECT_EQ(field(chn, "Name of channel " + std::string(ext + 1)).substr(0, 16), code);
    codes.push_back(code);
  }
  // The first occupant (position 1, a two-link model: dummy type 00), its head in g, unfiltered;
  // its lap belt (B6); the sled.
  for (const char* expected : {"11HEAD000000ACX0", "11HEAD000000ACR0", "11SEBEB60000FOR0", "10SLED000000ACX0"})
    EXPECT_NE(std::find(codes.begin(), codes.end(), expected), codes.end()) << expected;
  const size_t head = std::find(codes.begin(), codes.end(), "11HEAD000000ACX0") - codes.begin() + 1;
  char ext[8];
  std::snprintf(ext, sizeof ext, ".%03zu", head);
  EXPECT_EQ(field(dir / "Channel" / (std::string("out") + ext), "Unit"), "g");
  EXPECT_EQ(field(dir / "Channel" / (std::string("out") + ext), "Laboratory channel code"), "center.head.accel.x");
}

TEST(ExportIsoMme, ReadBackBySeatsimCriteriaGivesTheRunsCriteria) {
  const fs::path out = finished_run() / "out", dir = finished_run() / "iso-criteria";
  fs::remove_all(dir);
  ASSERT_EQ(cli_test::run({"export", out.string(), "--iso-mme", dir.string(), "-q"}, 60.0).exit_code, 0);
  const cli_test::Result c =
      cli_test::run({"criteria", (dir / "out.mme").string(), "--regulation", "14cfr25.562", "--json"}, 60.0);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const nlohmann::json read_back = nlohmann::json::parse(c.out)["criteria"];
  const nlohmann::json run = nlohmann::json::parse(read_text(out / "summary.json"))["occupants"][0]["criteria"];
  int compared = 0;
  for (const nlohmann::json& ran : run) {
    if (ran["channel"].get<std::string>().find("margin") != std::string::npos) continue;  // belt positions: not exported
    for (const nlohmann::json& back : read_back) {
      if (back["id"] != ran["id"]) continue;
      const double v = ran["value"], w = back["value"];
      EXPECT_NEAR(w, v, 1e-6 * std::max(1.0, std::abs(v))) << ran["name"];
      EXPECT_EQ(back["limit"], ran["limit"]) << ran["name"];
      ++compared;
    }
  }
  EXPECT_GE(compared, 3) << c.out;  // HIC and the head's peak, the lap belt
}

TEST(ExportIsoMme, BadArgumentsExitTwoAndWriteNothing) {
  const fs::path out = finished_run() / "out";
  const fs::path busy = fresh_dir("export-busy");
  write_text(busy / "mine.txt", "a user's file\n");
  const cli_test::Result full = cli_test::run({"export", out.string(), "--iso-mme", busy.string()}, 30.0);
  EXPECT_EQ(full.exit_code, 2);
  EXPECT_NE(full.err.find("--iso-mme"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("expected a new or empty folder"), std::string::npos) << full.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(busy), fs::directory_iterator()), 1);
  const fs::path target = fresh_dir("export-none") / "iso";
  const cli_test::Result no_run = cli_test::run({"export", (busy / "nothing").string(), "--iso-mme", target.string()}, 30.0);
  EXPECT_EQ(no_run.exit_code, 2);
  EXPECT_NE(no_run.err.find("nothing"), std::string::npos) << no_run.err;
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(cli_test::run({"export", out.string()}, 30.0).exit_code, 2);  // --iso-mme is required
}

}  // namespace
