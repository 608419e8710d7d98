// Tests sim/criteria/acceleration_clip.cpp, dri.cpp and nij.cpp against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/core/units.h"
#include "sim/criteria/acceleration_clip.h"
#include "sim/criteria/dri.h"
#include "sim/criteria/nij.h"
#include "tests/criteria/dri_half_sine.h"

namespace sim {
namespace {

constexpr double g = kStandardGravity;

TEST(AccelerationClip, PulseOfExactly3msAboveALevelGivesThatLevel) {
  // 20 g base, 80 g for exactly 3 ms (steps at 10 and 13 ms).
  const std::vector<double> t = {0.0, 0.010, 0.010, 0.013, 0.013, 0.040};
  const std::vector<double> a = {20 * g, 20 * g, 80 * g, 80 * g, 20 * g, 20 * g};
  for (ClipDefinition d : {ClipDefinition::Cumulative, ClipDefinition::Continuous}) {
    const WindowResult r = acceleration_clip(t, a, 0.003, d);
    EXPECT_NEAR(r.value, 80 * g, 1e-9) << static_cast<int>(d);  // round-off of times near 0.013
  }
}

TEST(AccelerationClip, TriangleGivesClosedForm) {
  // Triangle 0 → 90 g at 8 ms → 0 at 20 ms: time above L is T (1 − L/P), = 3 ms at L = P (1 − 3/20).
  std::vector<double> t, a;
  for (int k = 0; k <= 200; ++k) {
    const double tk = k * 1e-4;
    t.push_back(tk);
    a.push_back(90 * g * (tk <= 0.008 ? tk / 0.008 : (0.020 - tk) / 0.012));
  }
  const double want = 90 * g * (1.0 - 3.0 / 20.0);
  // Exact on the interpolant, which is the triangle itself (8 ms is a sample): round-off only.
  EXPECT_NEAR(acceleration_clip(t, a, 0.003, ClipDefinition::Cumulative).value, want, 1e-9 * want);
  const WindowResult c = acceleration_clip(t, a, 0.003, ClipDefinition::Continuous);
  EXPECT_NEAR(c.value, want, 1e-9 * want);
  EXPECT_NEAR(c.t_end - c.t_start, 0.003, 1e-15);
}

TEST(AccelerationClip, CumulativeAndContinuousDifferForTwoShortPeaks) {
  // Two 2 ms spikes of 80 g on 20 g, 5 ms apart: 4 ms cumulative above 79 g, but no 3 ms unbroken.
  const std::vector<double> t = {0.0, 0.010, 0.010, 0.012, 0.012, 0.017, 0.017, 0.019, 0.019, 0.040};
  const std::vector<double> a = {20 * g, 20 * g, 80 * g, 80 * g, 20 * g, 20 * g, 80 * g, 80 * g, 20 * g, 20 * g};
  EXPECT_NEAR(acceleration_clip(t, a, 0.003, ClipDefinition::Cumulative).value, 80 * g, 1e-9);
  EXPECT_NEAR(acceleration_clip(t, a, 0.003, ClipDefinition::Continuous).value, 20 * g, 1e-9);
}

// SOM-TA eq. 104 for a step z̈ = A from rest: δ(t) = (A/ω²)(1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t)),
// whose first maximum at t = π/ω_d gives DRI = (A/g)(1 + exp(−ζπ/√(1−ζ²))).
TEST(Dri, StepEqualsAnalyticResponse) {
  const DriModel m;
  const double accel = 15 * g;
  std::vector<double> t, a;
  for (int k = 0; k <= 3000; ++k) {  // 0.3 s at 10 kHz
    t.push_back(k * 1e-4);
    a.push_back(accel);
  }
  const DriResult r = dri(t, a, m);
  const double zeta = m.damping_ratio;
  const double want = accel / g * (1.0 + std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta)));
  // The step is exactly piecewise linear and the integration exact; the in-step peak search
  // bisects to 1e-15 of a step: round-off only.
  EXPECT_NEAR(r.compression.value, want, 1e-10 * want);
  EXPECT_NEAR(r.compression.t_start, kPi / (m.natural_frequency * std::sqrt(1.0 - zeta * zeta)), 1e-7);
  EXPECT_NEAR(dri(t, a, m).compression.value * g / accel, 1.4857, 1e-4);  // DRI per g of a step
}

TEST(Dri, HalfSineEqualsAnalyticResponse) {
  const DriModel m;
  const double A = 20 * g, T = 0.05;
  std::vector<double> t, a;
  const double dt = 2e-6;
  for (int k = 0; k <= 150000; ++k) {  // 0.3 s
    const double tk = k * dt;
    t.push_back(tk);
    a.push_back(tk < T ? A * std::sin(kPi * tk / T) : 0.0);
  }
  const dri_test::Peak want = dri_test::half_sine_dri(A, T, m);
  const DriResult r = dri(t, a, m);
  // The only error is the linear interpolation of the sine between samples, ≈ (Ω dt)²/12 ≈ 1.3e-9
  // relative (Ω = π/T); 1e-8 leaves a margin for the peak's sensitivity.
  EXPECT_NEAR(r.compression.value / want.dri, 1.0, 1e-8);
  EXPECT_NEAR(r.compression.t_start, want.time, 1e-5);
}

TEST(Dri, RejectsBadModel) {
  DriModel m;
  m.damping_ratio = 1.5;
  EXPECT_THROW(dri(std::vector<double>{0.0, 1e-3}, std::vector<double>{0.0, 0.0}, m), std::invalid_argument);
}

TEST(Nij, PureTensionIsForceOverIntercept) {
  const NijIntercepts c = nij_intercepts(DummySize::Hybrid3Male50);
  const std::vector<double> t = {0.0, 0.01, 0.02}, fz = {0.0, 3000.0, 1000.0}, zero = {0.0, 0.0, 0.0};
  const NijResult r = nij(t, zero, fz, zero, c);
  EXPECT_DOUBLE_EQ(r.max.value, 3000.0 / 6806.0);
  EXPECT_EQ(r.max_quadrant, "NTF");  // M = 0 counts as flexion
  EXPECT_DOUBLE_EQ(r.max.t_start, 0.01);
}

TEST(Nij, QuadrantsAndCondyleCorrection) {
  const NijIntercepts c = nij_intercepts(DummySize::Hybrid3Female5);
  // Compression 1940 N with extension 33.5 N·m: 0.5 + 0.5 = 1.0 in NCE.
  const std::vector<double> t = {0.0, 0.01}, fz = {0.0, -1940.0}, my = {0.0, -33.5}, fx0 = {0.0, 0.0};
  const NijResult r = nij(t, fx0, fz, my, c);
  EXPECT_NEAR(r.compression_extension.value, 1.0, 1e-12);
  EXPECT_EQ(r.max_quadrant, "NCE");
  // Fx alone gives M_OC = −D Fx: 1000 N forward shear → 17.78 N·m extension.
  const std::vector<double> fx = {0.0, 1000.0}, zero = {0.0, 0.0};
  const NijResult s = nij(t, fx, zero, zero, c);
  EXPECT_NEAR(s.tension_extension.value, 17.78 / 67.0, 1e-12);
  EXPECT_THROW(nij(t, fx, zero, std::vector<double>{0.0}, c), std::invalid_argument);
}

}  // namespace
}  // namespace sim
