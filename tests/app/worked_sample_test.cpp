// The worked test-comparison sample (issue 18 item 1), samples/test-comparison-ford-sled: its
// report holds every mapped channel with test and simulation, its CFC, ISO/TS 18571 and
// Sprague–Geers numbers and the test file's SHA-256, and says the test data is synthetic; the
// same test from the CSV (`report --test ... --map map-csv.yaml`) rates as the ISO-MME does.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/core/sha256.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::read_text;

const fs::path kSample = fs::path(SEATSIM_SOURCE_DIR) / "samples" / "test-comparison-ford-sled";
const char* const kChannels[] = {"driver.head.accel.x", "driver.chest.accel.x", "driver.pelvis.accel.x",
                                 "belt.lap.lap.force", "belt.shoulder.shoulder_left.force"};

std::string pdf_text(const fs::path& pdf) {
  const fs::path txt = pdf.parent_path() / "report.txt";
  EXPECT_EQ(std::system(("pdftotext -layout '" + pdf.string() + "' '" + txt.string() + "'").c_str()), 0);
  return read_text(txt);
}

TEST(WorkedSample, ReportComparesEveryMappedChannelAndTheCsvRatesAsTheIsoMme) {
  const fs::path out = cli_test::fresh_dir("worked-sample") / "out";
  const cli_test::Result r = cli_test::run({"run", (kSample / "deck.yaml").string(), "-o", out.string(), "-q"}, 120.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json iso = nlohmann::json::parse(read_text(out / "summary.json"))["correlation"];
  ASSERT_EQ(iso.size(), std::size(kChannels));
  const std::string mme_hash = sim::sha256_hex(read_text(kSample / "test" / "ford-mid-synthetic.mme"));
  for (size_t k = 0; k < iso.size(); ++k) {
    EXPECT_EQ(iso[k]["sim_channel"], kChannels[k]);
    EXPECT_FALSE(iso[k]["rating"].is_null()) << kChannels[k];
    EXPECT_EQ(iso[k]["cfc"], k < 3 ? 180 : 60) << kChannels[k];
    EXPECT_EQ(iso[k]["source_sha256"], mme_hash);
  }
  const std::string report = pdf_text(out / "report.pdf");
  EXPECT_NE(report.find("SYNTHETIC"), std::string::npos);
  EXPECT_NE(report.find("Comparison with the test"), std::string::npos);
  EXPECT_NE(report.find(mme_hash.substr(0, 16)), std::string::npos);
  for (const char* code : {"11HEAD0000H3ACX0", "11SEBEB60000FOR0"}) EXPECT_NE(report.find(code), std::string::npos) << code;

  const cli_test::Result csv = cli_test::run({"report", out.string(), "--test", (kSample / "test" / "ford-mid-synthetic.csv").string(),
                                              "--map", (kSample / "map-csv.yaml").string(), "-q"}, 60.0);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const nlohmann::json from_csv = nlohmann::json::parse(read_text(out / "summary.json"))["correlation"];
  ASSERT_EQ(from_csv.size(), iso.size());
  for (size_t k = 0; k < iso.size(); ++k) {
    // The same samples to 6 digits (belts in kN in the CSV, in N in the ISO-MME files).
    EXPECT_NEAR(from_csv[k]["rating"]["R"].get<double>(), iso[k]["rating"]["R"].get<double>(), 1e-4) << kChannels[k];
    EXPECT_NEAR(from_csv[k]["sprague_geers"]["M"].get<double>(), iso[k]["sprague_geers"]["M"].get<double>(), 1e-4);
  }
}

}  // namespace

namespace {

// `compare A B --test FILE`: both runs rated against the test in one report, the run the test
// supports named per channel, and the runs' own folders left as they were. The synthetic test is
// a run with the seat friction 0.50 (samples/test-comparison-ford-sled/README.md), so B, run with
// 0.50, must come out closer than A (the deck's 0.62) or even, on every channel.
TEST(WorkedSample, CompareRatesBothRunsAgainstTheTestAndNamesTheCloser) {
  const fs::path dir = cli_test::fresh_dir("worked-sample-compare");
  const fs::path a = dir / "a", b = dir / "b", ab = dir / "ab";
  const std::string deck = (kSample / "deck.yaml").string();
  ASSERT_EQ(cli_test::run({"run", deck, "-o", a.string(), "-q", "--no-frames"}, 120.0).exit_code, 0);
  ASSERT_EQ(cli_test::run({"run", deck, "-o", b.string(), "-q", "--no-frames", "--set", "contacts.0.friction.coefficient=0.5"}, 120.0)
                .exit_code,
            0);
  const std::string a_recording = read_text(a / "recording.json");
  const std::string test = (kSample / "test" / "ford-mid-synthetic.mme").string();
  const cli_test::Result r = cli_test::run(
      {"compare", a.string(), b.string(), "-o", ab.string(), "--label-a", "mu 0.62", "--label-b", "mu 0.50", "--test", test, "-q"}, 120.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = pdf_text(ab / "report.pdf");
  EXPECT_NE(report.find("Test comparison, mu 0.62 and mu 0.50 against the test"), std::string::npos);
  const std::string html = read_text(ab / "report.html");
  for (const char* channel : kChannels) {
    // The table row: channel ... closer run, read from the HTML where each row is one <tr>.
    const size_t row = html.find(">" + std::string(channel) + "</td>", html.find("Test comparison, mu 0.62"));
    ASSERT_NE(row, std::string::npos) << channel;
    const std::string tr = html.substr(row, html.find("</tr>", row) - row);
    EXPECT_TRUE(tr.find(">mu 0.50</td>") != std::string::npos || tr.find(">even</td>") != std::string::npos) << tr;
    EXPECT_EQ(tr.find(">mu 0.62</td>"), std::string::npos) << tr;
  }
  EXPECT_EQ(read_text(a / "recording.json"), a_recording);  // the compared run is not rewritten
  // A run without a mapping of its own needs --map.
  const fs::path bare = dir / "bare";
  ASSERT_EQ(cli_test::run({"run", deck, "-o", bare.string(), "-q", "--no-frames", "--no-report", "--set", "test_data=[]"}, 120.0).exit_code, 0);
  const cli_test::Result no_map = cli_test::run({"compare", a.string(), bare.string(), "-o", (dir / "x").string(), "--test", test, "-q"}, 60.0);
  EXPECT_EQ(no_map.exit_code, 2);
  EXPECT_NE(no_map.err.find("--map"), std::string::npos) << no_map.err;
  EXPECT_FALSE(fs::exists(dir / "x" / "report.pdf"));
}

}  // namespace

namespace {

// `cross_plot: true` on a mapped channel adds its cross plot (simulation against test, with the
// line of equality) to the report, and only for that channel; the choice is kept in
// recording.json, so a later `report OUT` draws it again.
TEST(WorkedSample, CrossPlotWhereTheMappingAsksForIt) {
  const fs::path dir = cli_test::fresh_dir("worked-sample-cross");
  const fs::path out = dir / "out";
  ASSERT_EQ(cli_test::run({"run", (kSample / "deck.yaml").string(), "-o", out.string(), "-q", "--no-frames"}, 120.0).exit_code, 0);
  const auto cross_plots = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(out / "report_assets"))
      if (e.path().filename().string().rfind("cross_", 0) == 0) names.push_back(e.path().filename().string());
    return names;
  };
  EXPECT_TRUE(cross_plots().empty());
  std::string map = read_text(kSample / "map-csv.yaml");
  const std::string chest = "sim: driver.chest.accel.x}";
  ASSERT_NE(map.find(chest), std::string::npos);
  map.replace(map.find(chest), chest.size(), "sim: driver.chest.accel.x, cross_plot: true}");
  const fs::path map_file = dir / "map-cross.yaml";
  std::ofstream(map_file) << map;
  const std::string csv = (kSample / "test" / "ford-mid-synthetic.csv").string();
  ASSERT_EQ(cli_test::run({"report", out.string(), "--test", csv, "--map", map_file.string(), "-q"}, 60.0).exit_code, 0);
  ASSERT_EQ(cross_plots().size(), 1u);
  const std::string svg = read_text(out / "report_assets" / cross_plots().front());
  EXPECT_NE(svg.find("line of equality"), std::string::npos);
  EXPECT_NE(svg.find("driver.chest.accel.x"), std::string::npos);
  EXPECT_NE(pdf_text(out / "report.pdf").find("Cross plot of driver.chest.accel.x"), std::string::npos);
  fs::remove_all(out / "report_assets");
  ASSERT_EQ(cli_test::run({"report", out.string(), "-q"}, 60.0).exit_code, 0);
  EXPECT_EQ(cross_plots().size(), 1u);
}

}  // namespace
