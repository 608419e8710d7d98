// Tests sim/study/certification_matrix.cpp through load_study and design_points: the 25.562
// matrix of tests/data/study/far25_562_matrix.yaml is Test 1 (level floor, the deck's yaw) and
// Test 2 with the floor warped left or right and the seat yawed left or right, each for every
// occupant file and seat place: 5 × 2 × 3 = 30 points, the rule's factors first, set by the keys
// the study states.
#include <gtest/gtest.h>

#include <set>

#include "sim/core/error.h"
#include "sim/study/design.h"
#include "sim/study/load_study.h"
#include "tests/app/cli_runner.h"

namespace sim::study {
namespace {

const std::filesystem::path kData = std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "study";

TEST(CertificationMatrix, ExpandsTo25562TestsTimesOccupantsTimesPlaces) {
  const StudySpec s = load_study(kData / "far25_562_matrix.yaml");
  ASSERT_EQ(s.factors.size(), 5u);
  EXPECT_EQ(s.design.rule_factors, 3u);
  EXPECT_EQ(s.factors[0].key, "pulse.standard.name");
  EXPECT_EQ(s.factors[1].key, "seat.supports");
  EXPECT_EQ(s.factors[2].key, "pulse.standard.yaw_right");
  EXPECT_EQ(s.factors[3].key, "occupants.1.model");
  EXPECT_EQ(s.factors[4].key, "occupants.1.place");
  const std::vector<Point> points = design_points(s);
  ASSERT_EQ(points.size(), 30u);
  // Test 1 first: the test1 pulse on the level floor, the yaw left as the deck has it.
  EXPECT_EQ(points[0].values[0], "far25.562-test1");
  EXPECT_EQ(points[0].values[1], s.design.floor_warp.level);
  EXPECT_FALSE(points[0].values[2].has_value());
  EXPECT_EQ(points[0].values[3], "somta-part572-50th-3d");
  EXPECT_EQ(points[0].values[4], "1");
  EXPECT_EQ(points[5].values[3], "hybrid3-50th");
  EXPECT_EQ(points[5].values[4], "3");
  std::set<std::vector<std::string>> tests;
  for (size_t i = 0; i < points.size(); i += 6) tests.insert({points[i].labels[0], points[i].labels[1], points[i].labels[2]});
  const std::set<std::vector<std::string>> expected{{"Test 1", "level", ""},       {"Test 2", "left", "left"},
                                                    {"Test 2", "left", "right"},   {"Test 2", "right", "left"},
                                                    {"Test 2", "right", "right"}};
  EXPECT_EQ(tests, expected);
  EXPECT_EQ(points[6].values[1], s.design.floor_warp.left);
  EXPECT_EQ(points[6].values[2], "false");
  EXPECT_EQ(points[29].values[1], s.design.floor_warp.right);
  EXPECT_EQ(points[29].values[2], "true");
}

TEST(CertificationMatrix, AnUnknownRuleOrAMissingWarpIsRefusedNamingTheKey) {
  const std::filesystem::path dir = cli_test::fresh_dir("matrix-bad");
  const std::string head = "base: deck.yaml\nfactors: []\nresponses: [{name: v, summary: /verdict}]\n";
  cli_test::write_text(dir / "rule.yaml", head + "design: {type: certification_matrix, rule: \"25.561\", floor_warp: "
                                                 "{key: a, level: '0', left: '1', right: '2'}}\n");
  try {
    load_study(dir / "rule.yaml");
    ADD_FAILURE() << "an unknown rule was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a rule the certification matrix knows (25.562), found '25.561'"),
              std::string::npos) << e.what();
  }
  cli_test::write_text(dir / "warp.yaml", head + "design: {type: certification_matrix, rule: \"25.562\"}\n");
  try {
    load_study(dir / "warp.yaml");
    ADD_FAILURE() << "a matrix without floor_warp was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs floor_warp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim::study
