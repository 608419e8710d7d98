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
