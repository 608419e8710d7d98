// The filter of a test comparison (issue 18 item 3): the class the mapping names, else the test
// channel's own class, else none, and never the other curve's; the test and the simulated curve
// are both filtered at it before they are rated, and the report plots what was rated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/overlay_rating.h"
#include "sim/testdata/test_mapping.h"

namespace sim {
namespace {

constexpr double kDt = 1e-4;

// 0.2 s of a 40 ms half-sine with a 2 kHz ripple: CFC 60 takes the ripple out, unfiltered keeps it.
std::vector<double> rippled(const std::vector<double>& t) {
  std::vector<double> v;
  for (double x : t) v.push_back((x < 0.04 ? 100.0 * std::sin(M_PI * x / 0.04) : 0.0) + 5.0 * std::sin(2 * M_PI * 2000.0 * x));
  return v;
}

struct Case {
  Recording rec;
  TestData data;
  TestChannelMap map;
};

Case make_case() {
  Case c;
  for (int k = 0; k <= 2000; ++k) c.rec.time.push_back(k * kDt);
  const size_t i = c.rec.add_channel("occ.head.accel.x", "m/s^2", "occ_accel", "acceleration");
  c.rec.channels[i].values = rippled(c.rec.time);
  // The overlay records the file's SHA-256: a file must exist (its content does not matter here).
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "comparison_filter_test.csv";
  std::ofstream(file) << "time [s],HEADX [m/s^2]\n";
  TestSignal s{"HEADX", "", "m/s^2", file.string(), c.rec.time, rippled(c.rec.time), std::nullopt};
  c.data.source = file.string();
  c.data.signals.push_back(s);
  c.map.test = "HEADX";
  c.map.sim = "occ.head.accel.x";
  c.map.key = "test_data[0].channels[0]";
  return c;
}

TEST(ComparisonFilter, TheMappingsClassThenTheFilesOwnThenNone) {
  Case c = make_case();
  TestSignal& s = c.data.signals[0];
  EXPECT_EQ(comparison_class(c.map, s), std::make_pair(std::optional<Cfc>(), std::string("none named")));
  s.recorded_cfc = 180;
  EXPECT_EQ(comparison_class(c.map, s), std::make_pair(std::optional<Cfc>(Cfc::k180), std::string("test file")));
  c.map.cfc = 60;
  EXPECT_EQ(comparison_class(c.map, s), std::make_pair(std::optional<Cfc>(Cfc::k60), std::string("deck")));
  c.map.cfc = 0;  // `cfc: none`: both unfiltered, whatever the file says
  EXPECT_EQ(comparison_class(c.map, s), std::make_pair(std::optional<Cfc>(), std::string("deck")));
}

TEST(ComparisonFilter, BothCurvesAreFilteredAtTheNamedClassBeforeTheyAreRated) {
  Case c = make_case();
  c.map.cfc = 60;
  add_test_overlays(c.data, std::vector<TestChannelMap>{c.map}, c.rec);
  rate_overlays(c.rec);
  const TestOverlay& o = c.rec.test_data.at(0);
  EXPECT_EQ(o.cfc, std::optional<int>(60));
  EXPECT_EQ(o.cfc_source, "deck");
  const std::vector<double> expected = cfc_filter(rippled(c.rec.time), kDt, Cfc::k60);
  ASSERT_EQ(o.values.size(), expected.size());
  ASSERT_EQ(o.sim_values.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_DOUBLE_EQ(o.values[k], expected[k]) << k;
    EXPECT_DOUBLE_EQ(o.sim_values[k], expected[k]) << k;
  }
  // The same curve on both sides, filtered alike: a perfect rating.
  ASSERT_TRUE(o.rating);
  EXPECT_NEAR(o.rating->overall, 1.0, 1e-12);
}

TEST(ComparisonFilter, UnnamedMeansBothUnfilteredNotTheSimulationsClass) {
  Case c = make_case();
  add_test_overlays(c.data, std::vector<TestChannelMap>{c.map}, c.rec);
  rate_overlays(c.rec);
  const TestOverlay& o = c.rec.test_data.at(0);
  EXPECT_FALSE(o.cfc);
  EXPECT_EQ(o.cfc_source, "none named");
  EXPECT_EQ(o.values, rippled(c.rec.time));
  EXPECT_EQ(o.sim_values, c.rec.channels[0].values);
}

}  // namespace
}  // namespace sim
