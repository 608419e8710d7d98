// The validation metrics beside ISO/TS 18571 (peaks, corridor deviation) against hand-computed
// values, and the checks against thresholds (sim/testdata/validation_checks.h): a metric that
// cannot be formed is "not assessed", never passed; R must exceed its limit.
#include <gtest/gtest.h>

#include <vector>

#include "sim/testdata/overlay_rating.h"
#include "sim/testdata/validation_checks.h"

namespace sim {
namespace {

TEST(ValidationMetrics, PeaksAreTheLargestMagnitudesWithSignAndTime) {
  const std::vector<double> t{0.0, 0.01, 0.02, 0.03}, test{0.0, -5.0, 4.0, 0.0}, sim{0.0, 1.0, -6.0, 2.0};
  const std::optional<PeakComparison> p = compare_peaks(t, test, sim);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->test, -5.0);
  EXPECT_EQ(p->test_time, 0.01);
  EXPECT_EQ(p->sim, -6.0);
  EXPECT_EQ(p->sim_time, 0.02);
  EXPECT_DOUBLE_EQ(p->difference(), -0.2);  // (−6 − (−5)) / 5
  EXPECT_DOUBLE_EQ(p->time_difference(), 0.01);
  EXPECT_FALSE(compare_peaks(t, std::vector<double>(4, 0.0), sim));
}

TEST(ValidationMetrics, CorridorDeviationIsTheWorstGapOverTheTestPeak) {
  const std::vector<double> test{0.0, 10.0, 5.0}, sim{1.0, 9.0, 7.5};
  EXPECT_DOUBLE_EQ(*corridor_deviation(test, sim), 0.25);  // |7.5 − 5| / 10
  EXPECT_FALSE(corridor_deviation(std::vector<double>(3, 0.0), sim));
}

TestOverlay overlay_with_metrics() {
  TestOverlay o;
  o.rating = CorrelationRating{0.9, 0.9, 0.9, 0.9, 0.8, "fair"};
  o.sprague_geers = SpragueGeers{-0.3, 0.41, 0.5};
  o.peak = PeakComparison{10.0, 0.046875, 11.0, 0.0546875};  // 3/64 s and 7/128 s: 1/128 s apart, exactly
  o.corridor_deviation = 0.15;
  return o;
}

const ValidationCheck* find(const TestOverlay& o, const std::string& metric) {
  for (const ValidationCheck& c : o.checks)
    if (c.metric == metric) return &c;
  return nullptr;
}

TEST(ValidationChecks, TheDefaultsJudgeRAndSpragueGeersMAndP) {
  TestOverlay o = overlay_with_metrics();
  judge_overlay(o);
  ASSERT_EQ(o.checks.size(), 3u);
  EXPECT_EQ(find(o, "R")->status, "fail");  // R = 0.8 is not above 0.8 (ISO: 'good' is R > 0.8)
  EXPECT_EQ(find(o, "SG M")->status, "pass");  // |−0.3| ≤ 0.4
  EXPECT_EQ(find(o, "SG P")->status, "fail");  // 0.41 > 0.4
  EXPECT_EQ(o.verdict, "fail");
}

TEST(ValidationChecks, EveryThresholdTheDeckSetsIsJudged) {
  TestOverlay o = overlay_with_metrics();
  o.thresholds = {0.79, 0.3, 0.5, 0.5, 0.1, 0.0078125, 0.15};
  judge_overlay(o);
  ASSERT_EQ(o.checks.size(), 7u);
  for (const ValidationCheck& c : o.checks) EXPECT_EQ(c.status, "pass") << c.metric;  // each at its bound
  EXPECT_EQ(o.verdict, "pass");
  o.thresholds.max_peak_time_difference = 0.0078;
  judge_overlay(o);
  EXPECT_EQ(find(o, "peak time")->status, "fail");
  EXPECT_EQ(find(o, "peak time")->unit, "s");
}

TEST(ValidationChecks, AMetricThatCouldNotBeFormedIsNotAssessedNeverPassed) {
  TestOverlay o = overlay_with_metrics();
  o.thresholds.min_rating = 0.5;
  o.thresholds.max_sg_phase = 0.5;
  o.sprague_geers.reset();
  judge_overlay(o);
  EXPECT_EQ(find(o, "R")->status, "pass");
  EXPECT_EQ(find(o, "SG M")->status, "not assessed");
  EXPECT_FALSE(find(o, "SG M")->value);
  EXPECT_EQ(o.verdict, "incomplete");
  o.thresholds = {std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  judge_overlay(o);
  EXPECT_TRUE(o.checks.empty());
  EXPECT_EQ(o.verdict, "reported");
}

TEST(ValidationChecks, TheRunsVerdictIsItsWorstChannel) {
  std::vector<TestOverlay> v(3);
  v[0].verdict = "pass", v[1].verdict = "reported", v[2].verdict = "incomplete";
  EXPECT_EQ(validation_verdict(v), "incomplete");
  v[1].verdict = "fail";
  EXPECT_EQ(validation_verdict(v), "fail");
  EXPECT_EQ(validation_verdict({}), "reported");
  v = std::vector<TestOverlay>(2);
  v[0].verdict = "pass", v[1].verdict = "reported";
  EXPECT_EQ(validation_verdict(v), "pass");
}

}  // namespace
}  // namespace sim
