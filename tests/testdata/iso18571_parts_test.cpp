// Tests sim/testdata/pearson_shift.cpp and sim/testdata/banded_dtw.cpp against the direct forms of
// the standard (tests/oracles/iso18571_direct.h): the same shift and the same warped magnitude
// error, to the last bit for DTW, on curves of many lengths, bands and shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "oracles/iso18571_direct.h"
#include "sim/testdata/banded_dtw.h"
#include "sim/testdata/pearson_shift.h"

namespace sim {
namespace {

// A smooth pulse with noise: what a test curve looks like, plus a random phase and amplitude.
std::vector<double> noisy_pulse(std::mt19937& rng, size_t n, double centre) {
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> amplitude(0.5, 1.5), width(0.05, 0.2);
  const double a = amplitude(rng), w = width(rng);
  std::vector<double> x(n);
  for (size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(n);
    x[k] = a * std::exp(-std::pow((s - centre) / w, 2)) + noise(rng);
  }
  return x;
}

TEST(Iso18571Parts, PhaseShiftIsTheDirectSearchs) {
  std::mt19937 rng(18571);
  std::uniform_real_distribution<double> centre(0.3, 0.7);
  for (size_t n : {12u, 50u, 101u, 400u, 1000u})
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<double> t = noisy_pulse(rng, n, centre(rng)), c = noisy_pulse(rng, n, centre(rng));
      const size_t max_shift = static_cast<size_t>(0.2 * static_cast<double>(n));
      EXPECT_EQ(best_pearson_shift(t, c, max_shift), oracles::best_shift_direct(t, c, max_shift)) << n << " " << trial;
    }
}

TEST(Iso18571Parts, PhaseShiftFindsAKnownDelay) {
  // C is T moved 37 samples later: moving C 37 to the left (+37) restores T exactly (correlation 1).
  std::mt19937 rng(7);
  const std::vector<double> base = noisy_pulse(rng, 1037, 0.5);
  const std::vector<double> t(base.begin() + 37, base.end()), c(base.begin(), base.end() - 37);
  EXPECT_EQ(best_pearson_shift(t, c, 200), 37);
  EXPECT_EQ(best_pearson_shift(c, t, 200), -37);
}

TEST(Iso18571Parts, ConstantCurvesGiveNoShift) {
  const std::vector<double> flat(300, 0.25), ramp = [] {
    std::vector<double> r(300);
    for (size_t k = 0; k < r.size(); ++k) r[k] = static_cast<double>(k);
    return r;
  }();
  EXPECT_EQ(best_pearson_shift(flat, ramp, 60), 0);
  EXPECT_EQ(best_pearson_shift(ramp, flat, 60), 0);
}

TEST(Iso18571Parts, BandedDtwIsTheFullMatrixsToTheLastBit) {
  std::mt19937 rng(2014);
  std::uniform_real_distribution<double> centre(0.3, 0.7);
  for (size_t n : {10u, 11u, 64u, 257u, 600u})
    for (double band : {0.01, 0.1, 0.25, 1.0})
      for (int trial = 0; trial < 5; ++trial) {
        const std::vector<double> t = noisy_pulse(rng, n, centre(rng)), c = noisy_pulse(rng, n, centre(rng));
        EXPECT_EQ(warped_magnitude_error(c, t, band), oracles::warped_magnitude_error_direct(c, t, band))
            << n << " band " << band << " trial " << trial;
      }
}

TEST(Iso18571Parts, BandedDtwOfEqualCurvesIsZeroAndOfAZeroReferenceInfinite) {
  std::mt19937 rng(3);
  const std::vector<double> t = noisy_pulse(rng, 200, 0.5), zero(200, 0.0);
  EXPECT_EQ(warped_magnitude_error(t, t, 0.1), 0.0);
  EXPECT_EQ(warped_magnitude_error(zero, zero, 0.1), 0.0);
  EXPECT_TRUE(std::isinf(warped_magnitude_error(t, zero, 0.1)));
}

}  // namespace
}  // namespace sim
