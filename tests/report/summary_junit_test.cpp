// Tests report/summary_json.cpp: summary.json and junit.xml carry the right counts and verdicts,
// and wall time is the only field that depends on the machine.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/summary_json.h"
#include "synthetic_recording.h"
#include "test_util.h"

namespace report {
namespace {

using report_test::count;

TEST(SummaryJson, CountsAndPerOccupantCriteria) {
  const sim::Recording rec = report_test::make_recording();
  const nlohmann::json j = nlohmann::json::parse(summary_json(rec));
  EXPECT_EQ(j["criteria_counts"]["total"], report_test::kCriteriaTotal);
  EXPECT_EQ(j["criteria_counts"]["passed"], report_test::kCriteriaPassed);
  EXPECT_EQ(j["criteria_counts"]["failed"], report_test::kCriteriaFailed);
  EXPECT_EQ(j["criteria_counts"]["reported_only"], report_test::kCriteriaReported);
  EXPECT_FALSE(j["pass"].get<bool>());
  EXPECT_EQ(j["deck"]["hash"], rec.facts.deck_hash);
  EXPECT_EQ(j["version"], "0.1.0");
  EXPECT_DOUBLE_EQ(j["energy_balance"]["max_error_fraction"].get<double>(), 0.0042);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 12.5);
  // Occupants in scene order, then the seat ("").
  ASSERT_EQ(j["occupants"].size(), 4u);
  EXPECT_EQ(j["occupants"][1]["name"], "center");
  EXPECT_FALSE(j["occupants"][1]["pass"].get<bool>());
  EXPECT_TRUE(j["occupants"][0]["pass"].get<bool>());
  EXPECT_EQ(j["occupants"][3]["name"], "");
  int failing = 0, total = 0;
  for (const auto& o : j["occupants"])
    for (const auto& c : o["criteria"]) {
      ++total;
      for (const char* key : {"name", "value", "unit", "limit", "pass", "status"}) EXPECT_TRUE(c.contains(key)) << key;
      if (c["status"] == "fail") {
        ++failing;
        EXPECT_EQ(c["id"], "lumbar_load");
        EXPECT_DOUBLE_EQ(c["value"].get<double>(), 7100.0);
        EXPECT_DOUBLE_EQ(c["limit"].get<double>(), 6672.0);
      }
    }
  EXPECT_EQ(total, report_test::kCriteriaTotal);
  EXPECT_EQ(failing, report_test::kCriteriaFailed);
  // The reported-only criterion has a null limit, and is neither passed nor failed.
  const nlohmann::json& reported = j["occupants"][1]["criteria"][5];
  EXPECT_TRUE(reported["limit"].is_null());
  EXPECT_TRUE(reported["pass"].is_null());
  EXPECT_EQ(reported["status"], "reported");
  // Every limited criterion is a verdict: 15 met, 1 not.
  EXPECT_EQ(j["verdict_counts"]["passed"], 15);
  EXPECT_EQ(j["verdict_counts"]["failed"], 1);
  EXPECT_EQ(j["verdict_counts"]["reported"], 0);
  EXPECT_EQ(j["verdicts"].size(), 16u);
  EXPECT_EQ(j["verdicts"][6]["id"], "center.lumbar_load");
  EXPECT_EQ(j["verdicts"][6]["status"], "fail");
  EXPECT_EQ(j["correlation"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["correlation"][0]["rating"]["R"].get<double>(), 0.894);
}

// SOM-TA 4.4.1: each predicted first contact with its time and approach speed, in time order.
TEST(SummaryJson, ListsThePredictedImpacts) {
  sim::Recording rec = report_test::make_recording();
  EXPECT_TRUE(nlohmann::json::parse(summary_json(rec))["impacts"].empty());
  rec.facts.impacts = {{"knee_seat_back:center.knee_left/seat_back", 0.0912, 6.25},
                       {"head_seat_back:center.head/seat_back", 0.1203, 9.5}};
  const nlohmann::json j = nlohmann::json::parse(summary_json(rec));
  ASSERT_EQ(j["impacts"].size(), 2u);
  EXPECT_EQ(j["impacts"][1]["contact"], "head_seat_back:center.head/seat_back");
  EXPECT_DOUBLE_EQ(j["impacts"][0]["time_s"].get<double>(), 0.0912);
  EXPECT_DOUBLE_EQ(j["impacts"][1]["approach_speed_m_s"].get<double>(), 9.5);
}

TEST(SummaryJson, OnlyWallTimeDiffersBetweenRunsOfOneDeck) {
  const std::string a = summary_json(report_test::make_recording({.wall_time = 10.0}));
  const std::string b = summary_json(report_test::make_recording({.wall_time = 31.7}));
  EXPECT_NE(a, b);
  nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  ja.erase("wall_time_s");
  jb.erase("wall_time_s");
  EXPECT_EQ(ja, jb);
  EXPECT_EQ(a, summary_json(report_test::make_recording({.wall_time = 10.0})));
}

// One test case per verdict, with value, limit and unit in its message, in the report's display
// units (kN, mm, ms: issue 18 item 7); a criterion without a limit is a skipped ("reported")
// case, never a passed one.
TEST(JunitXml, EachVerdictATestCaseAndReportedCriteriaSkipped) {
  const sim::Recording rec = report_test::make_recording();
  const std::string xml = junit_xml(rec);
  // 16 verdicts + 1 reported criterion + the "solution_completed" case.
  EXPECT_EQ(count(xml, "<testcase "), 18u);
  EXPECT_EQ(count(xml, "<failure "), static_cast<size_t>(report_test::kCriteriaFailed));
  EXPECT_NE(xml.find("<testsuites name=\"seatsim\" tests=\"18\" failures=\"1\" errors=\"0\" skipped=\"1\""),
            std::string::npos) << xml.substr(0, 200);
  EXPECT_NE(xml.find("<testsuite name=\"requirements\" tests=\"16\" failures=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"center.lumbar_load\">\n      <failure message=\"14 CFR 25.562(c)(7): Lumbar compressive "
                     "load: fail; value 7.1000 kN, limit 6.6720 kN"),
            std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"reported.center\" tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\">"),
            std::string::npos);
  EXPECT_NE(xml.find("name=\"head_excursion\">\n      <skipped message=\"Head excursion, forward = 612.00 mm: reported (no limit)\""),
            std::string::npos) << xml;
  // Well-formed XML (xmllint, from libxml2-utils).
  const auto dir = report_test::fresh_dir("junit");
  sim::Recording diverged = rec;
  diverged.facts.diverged = true;
  diverged.facts.divergence_message = "step 812: NaN in qdd of center.head <&>";
  std::ofstream(dir / "junit.xml") << xml;
  std::ofstream(dir / "diverged.xml") << junit_xml(diverged);
  int status = -1;
  report_test::run("xmllint --noout " + (dir / "junit.xml").string() + " " + (dir / "diverged.xml").string() + " 2>&1", &status);
  EXPECT_EQ(status, 0);
  const std::string dx = junit_xml(diverged);
  EXPECT_EQ(count(dx, "<failure "), 2u);
  EXPECT_NE(dx.find("failures=\"2\""), std::string::npos);
  EXPECT_NE(dx.find("&lt;&amp;&gt;"), std::string::npos);
}

}  // namespace
}  // namespace report
