// Tests sim/testdata/iso18571.cpp: the ISO/TS 18571 rating's limits, monotonicity and its
// sub-scores on hand-checkable cases, and the demo pair of the yeonsoo-p/ISO18571 scorer.
#include "sim/testdata/iso18571.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "sim/core/units.h"
#include "sim/testdata/csv_reader.h"

namespace sim {
namespace {

const std::string kDir = std::string(SEATSIM_TEST_DATA_DIR) + "/testdata/";

struct Curves {
  std::vector<double> t, a;
};

// A crash-like pulse: 1,000 samples at 0.1 ms.
Curves pulse(double shift = 0.0, double scale = 1.0, double offset = 0.0) {
  Curves c;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-4;
    c.t.push_back(t);
    c.a.push_back(offset + scale * (std::exp(-std::pow((t - 0.04 - shift) / 0.012, 2)) -
                                    0.3 * std::exp(-std::pow((t - 0.07 - shift) / 0.008, 2))));
  }
  return c;
}

TEST(Iso18571, IdenticalCurvesRateOne) {
  const Curves c = pulse();
  const CorrelationRating r = iso18571_rating(c.t, c.a, c.t, c.a);
  EXPECT_DOUBLE_EQ(r.corridor, 1.0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_DOUBLE_EQ(r.magnitude, 1.0);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
  EXPECT_DOUBLE_EQ(r.overall, 1.0);
  EXPECT_EQ(r.grade, "excellent");
}

TEST(Iso18571, FallsMonotonicallyWithOffset) {
  const Curves ref = pulse();
  double previous = 1.0;
  for (int k = 1; k <= 8; ++k) {
    const Curves cmp = pulse(0.0, 1.0, 0.03 * k);
    const CorrelationRating r = iso18571_rating(ref.t, ref.a, cmp.t, cmp.a);
    EXPECT_LT(r.overall, previous) << "offset " << 0.03 * k;
    // An offset changes neither the correlation (phase) nor the derivative (slope).
    EXPECT_DOUBLE_EQ(r.phase, 1.0);
    EXPECT_NEAR(r.slope, 1.0, 1e-12);
    previous = r.overall;
  }
  EXPECT_LT(previous, 0.8);
}

TEST(Iso18571, SubScoresOnHandCheckableCases) {
  const Curves ref = pulse();
  // Offset 0.2 everywhere, between δ_i = 0.05 max|T| and δ_o = 0.5 max|T| (max|T| ≈ 1):
  // Z = ((δ_o − 0.2)/(δ_o − δ_i))² at every sample.
  double t_max = 0.0;
  for (double v : ref.a) t_max = std::max(t_max, std::abs(v));
  const Curves up = pulse(0.0, 1.0, 0.2);
  EXPECT_NEAR(iso18571_rating(ref.t, ref.a, up.t, up.a).corridor,
              std::pow((0.5 * t_max - 0.2) / (0.45 * t_max), 2), 1e-12);
  // Scaled by 1.2: DTW keeps the diagonal for a pure scaling? Not necessarily, but ε_M ≤ 0.2,
  // so E_M ≥ (0.5 − 0.2)/0.5.
  const Curves big = pulse(0.0, 1.2);
  EXPECT_GE(iso18571_rating(ref.t, ref.a, big.t, big.a).magnitude, 0.6 - 1e-12);
  // Slope of a scaled curve: ε_S = 0.2 exactly (derivatives scale), E_S = (2 − 0.2)/2 = 0.9.
  EXPECT_NEAR(iso18571_rating(ref.t, ref.a, big.t, big.a).slope, 0.9, 1e-12);
  // A 2 ms delay (20 samples of 1,000; ε_P,max·N = 200): the phase search finds it, E_P = 0.9.
  const Curves late = pulse(0.002);
  const CorrelationRating r = iso18571_rating(ref.t, ref.a, late.t, late.a);
  EXPECT_NEAR(r.phase, 0.9, 1e-12);
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.94), "good");
  EXPECT_EQ(iso18571_grade(0.81), "good");
  EXPECT_EQ(iso18571_grade(0.6), "fair");
  EXPECT_EQ(iso18571_grade(0.58), "poor");
}

TEST(Iso18571, DemoPairOfPeerScorer) {
  // yeonsoo-p/ISO18571 examples: a synthetic reference and a time-shifted, rescaled comparison.
  // The peer publishes no score for this pair, so this checks only what the pair must give:
  // a real shift is found (0 < E_P < 1), every score lies in [0, 1] and R is their weighted sum.
  const TestData ref = read_csv(kDir + "iso18571_reference.csv");
  const TestData cmp = read_csv(kDir + "iso18571_comparison.csv");
  const TestSignal& t = ref.signals[0];
  const TestSignal& c = cmp.signals[0];
  const CorrelationRating r = iso18571_rating(t.time, t.values, c.time, c.values);
  std::cout << "demo pair: Z " << r.corridor << " E_P " << r.phase << " E_M " << r.magnitude << " E_S " << r.slope
            << " R " << r.overall << " " << r.grade << "\n";
  for (double s : {r.corridor, r.phase, r.magnitude, r.slope, r.overall}) {
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
  }
  EXPECT_LT(r.phase, 1.0);
  EXPECT_GT(r.phase, 0.0);
  EXPECT_NEAR(r.overall, 0.4 * r.corridor + 0.2 * (r.phase + r.magnitude + r.slope), 1e-15);
}

// The same pair as it stands in ../shared/reference-data: R 0.831 as recorded in docs/test-data.md.
TEST(Iso18571, SharedReferencePairKeepsItsRating) {
  const std::string dir = std::string(SEATSIM_SHARED_DIR) + "/reference-data/yeonsoo-p-ISO18571/";
  if (!std::filesystem::exists(dir + "reference.csv")) GTEST_SKIP() << "no " << dir;
  const TestSignal t = read_csv(dir + "reference.csv").signals[0];
  const TestSignal c = read_csv(dir + "comparison.csv").signals[0];
  const CorrelationRating r = iso18571_rating(t.time, t.values, c.time, c.values);
  EXPECT_NEAR(r.corridor, 0.653, 5e-4);
  EXPECT_NEAR(r.phase, 0.942, 5e-4);
  EXPECT_NEAR(r.magnitude, 0.951, 5e-4);
  EXPECT_NEAR(r.slope, 0.957, 5e-4);
  EXPECT_NEAR(r.overall, 0.831, 5e-4);
  EXPECT_EQ(r.grade, "good");
}

std::vector<double> times_two_to_the(std::vector<double> v, int e) {
  for (double& x : v) x = std::ldexp(x, e);
  return v;
}

// Values near DBL_MAX used to overflow the sums of squares to inf; the warping path's backtrack
// then stepped out of the band (SIGSEGV in seatsim correlate). Scaled by a power of two the
// rating must be the same to the last bit, and any finite magnitude must give a finite rating.
TEST(Iso18571, HugeAndTinyMagnitudesRateAsUnscaled) {
  const Curves ref = pulse(), cmp = pulse(0.002, 1.2, 0.05);
  const CorrelationRating r = iso18571_rating(ref.t, ref.a, cmp.t, cmp.a);
  for (int e : {1000, 1020, -1000}) {  // 1.25·2^1020 ≈ 1.4e307
    const CorrelationRating s =
        iso18571_rating(ref.t, times_two_to_the(ref.a, e), cmp.t, times_two_to_the(cmp.a, e));
    EXPECT_EQ(s.corridor, r.corridor) << e;
    EXPECT_EQ(s.phase, r.phase) << e;
    EXPECT_EQ(s.magnitude, r.magnitude) << e;
    EXPECT_EQ(s.slope, r.slope) << e;
    EXPECT_EQ(s.overall, r.overall) << e;
  }
  std::vector<double> huge_t = ref.a, huge_c = cmp.a;
  for (double& v : huge_t) v *= 1e308;
  for (double& v : huge_c) v *= 1e308 / 1.3;
  EXPECT_TRUE(std::isfinite(iso18571_rating(ref.t, huge_t, cmp.t, huge_c).overall));
  // The comparison 1e300 times the reference: nothing overflows, the rating is just poor.
  std::vector<double> far(cmp.a);
  for (double& v : far) v *= 1e300;
  const CorrelationRating p = iso18571_rating(ref.t, ref.a, cmp.t, far);
  EXPECT_TRUE(std::isfinite(p.overall));
  EXPECT_EQ(p.grade, "poor");
}

// A constant pair (here also at the edge of the double range, where a0·max|T| rounds to zero and
// the corridor was 0/0) must give a finite rating or say why it cannot: never NaN.
TEST(Iso18571, ConstantPairsNeverRateNaN) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::pair<double, double> pairs[] = {{3.0, 3.0}, {3.0, 5.0}, {0.1, 0.1}, {tiny, tiny}, {-tiny, -tiny},
                                             {1e308, 1e308}, {1e308, -1e308}, {9.81, 0.0}};
  for (const auto& [a, b] : pairs) {
    std::vector<double> t, x, y;
    for (int k = 0; k < 600; ++k) t.push_back(k * 1e-4), x.push_back(a), y.push_back(b);
    try {
      const CorrelationRating r = iso18571_rating(t, x, t, y);
      for (double s : {r.corridor, r.phase, r.magnitude, r.slope, r.overall}) {
        EXPECT_TRUE(std::isfinite(s)) << a << " vs " << b;
        EXPECT_GE(s, 0.0);
        EXPECT_LE(s, 1.0);
      }
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("iso18571"), std::string::npos) << e.what();
    }
  }
}

long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long value = -1;
  while (status >> key)
    if (key == "VmHWM:") return status >> value ? value : -1;
  return -1;
}

// 1.5 million reference samples (3 s at 500 kHz) against 600 comparison samples: the common grid
// used to take the reference's step, 1.5 million points, and banded DTW a matrix of 0.2·n²
// doubles. Bounded now (kIso18571MaxPoints): loose limits, the real figures are in
// bench/criteria_bench.cpp and docs/performance.md.
TEST(Iso18571, LongReferenceIsRatedInBoundedTimeAndMemory) {
  std::vector<double> rt(1500000), rv(1500000), ct(600), cv(600);
  auto f = [](double t) { return std::exp(-std::pow((t - 1.5) / 0.3, 2)); };
  for (size_t k = 0; k < rt.size(); ++k) rt[k] = static_cast<double>(k) * 2e-6, rv[k] = f(rt[k]);
  for (size_t k = 0; k < ct.size(); ++k) ct[k] = static_cast<double>(k) * 3.0 / 599.0, cv[k] = 1.1 * f(ct[k]);
  const long rss_before = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  const CorrelationRating r = iso18571_rating(rt, rv, ct, cv);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);  // ≈ 0.5 s here; 30 s only catches a return to n² doubles
  if (rss_before > 0) EXPECT_LT(peak_rss_kb() - rss_before, 500L * 1024) << "peak RSS grew too much";
  EXPECT_TRUE(std::isfinite(r.overall));
  EXPECT_GT(r.overall, 0.8);  // a 10 % scaling of a smooth pulse
}

TEST(Iso18571, RejectsTooShortOrZeroReference) {
  const std::vector<double> t = {0.0, 1e-4, 2e-4}, v = {1.0, 2.0, 3.0};
  EXPECT_THROW(iso18571_rating(t, v, t, v), std::invalid_argument);
  const Curves c = pulse();
  const std::vector<double> zero(c.a.size(), 0.0);
  EXPECT_THROW(iso18571_rating(c.t, zero, c.t, c.a), std::invalid_argument);
}

}  // namespace
}  // namespace sim

#include "sim/testdata/overlay.h"
#include "sim/testdata/overlay_rating.h"

namespace sim {
namespace {

TEST(RateOverlays, RatesEachOverlayAgainstItsChannel) {
  Recording rec;
  const Curves c = pulse();
  rec.time = c.t;
  rec.add_channel("sim.a", "1", "g", "x");
  rec.channels[0].values = c.a;
  TestSignal s{"test.a", "", "1", "mem", c.t, c.a, std::nullopt};
  rec.test_data.push_back(make_overlay(s, "sim.a", rec.time, std::nullopt));
  rate_overlays(rec);
  ASSERT_TRUE(rec.test_data[0].rating.has_value());
  EXPECT_DOUBLE_EQ(rec.test_data[0].rating->overall, 1.0);
  rec.test_data[0].sim_channel = "missing";
  EXPECT_THROW(rate_overlays(rec), std::invalid_argument);
}

// A test curve that gives no rating (zero everywhere) used to throw out of rate_overlays and end
// the run; it is "not rated" with the reason, and the other overlays are still rated.
TEST(RateOverlays, AnUnratableOverlayIsNotRatedWithItsReason) {
  Recording rec;
  const Curves c = pulse();
  rec.time = c.t;
  rec.add_channel("sim.a", "1", "g", "x");
  rec.channels[0].values = c.a;
  const TestSignal zero{"test.zero", "", "1", "mem", c.t, std::vector<double>(c.t.size(), 0.0), std::nullopt};
  const TestSignal same{"test.a", "", "1", "mem", c.t, c.a, std::nullopt};
  rec.test_data.push_back(make_overlay(zero, "sim.a", rec.time, std::nullopt));
  rec.test_data.push_back(make_overlay(same, "sim.a", rec.time, std::nullopt));
  ASSERT_NO_THROW(rate_overlays(rec));
  EXPECT_FALSE(rec.test_data[0].rating.has_value());
  EXPECT_EQ(rec.test_data[0].not_rated, "the reference curve is zero everywhere");
  ASSERT_TRUE(rec.test_data[1].rating.has_value());
  EXPECT_TRUE(rec.test_data[1].not_rated.empty());
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

// Provenance: the rating says over which interval, at which step and with which largest shift it
// was formed. The pulse's 1,000 samples at 0.1 ms rated against a comparison from 5 ms on: the
// shared interval is [5, 99.9] ms, 950 points at the reference's step; ε_P·N = 190 samples.
TEST(Iso18571, TheRatingSaysHowItWasFormed) {
  const Curves ref = pulse();
  Curves cmp = pulse(0.001);
  cmp.t.erase(cmp.t.begin(), cmp.t.begin() + 50);
  cmp.a.erase(cmp.a.begin(), cmp.a.begin() + 50);
  const CorrelationRating r = iso18571_rating(ref.t, ref.a, cmp.t, cmp.a);
  EXPECT_DOUBLE_EQ(r.t_start, 0.005);
  EXPECT_NEAR(r.t_end, 0.0999, 1e-12);
  EXPECT_DOUBLE_EQ(r.step, 1e-4);
  EXPECT_NEAR(r.max_shift, 190 * 1e-4, 1e-15);
}

}  // namespace
}  // namespace sim
