// Sprague–Geers errors against their closed forms (sim/testdata/sprague_geers.h).
#include "sim/testdata/sprague_geers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kPi = std::numbers::pi;

struct Curves {
  std::vector<double> t, m, c;
};

// n + 1 samples of one whole period (T = 0.1 s) of sin(ωt) and sin(ωt + φ) scaled by k: the
// trapezoidal sums of sin·sin, sin·cos over a whole period are those of the integrals, so
// I_mc / sqrt(I_mm I_cc) = cos φ and sqrt(I_cc / I_mm) = k.
Curves sines(double phi, double k, int n = 1000) {
  Curves s;
  const double w = 2.0 * kPi / 0.1;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.1 * i / n;
    s.t.push_back(t);
    s.m.push_back(std::sin(w * t));
    s.c.push_back(k * std::sin(w * t + phi));
  }
  return s;
}

TEST(SpragueGeers, ACurveScaledBy1Point3HasMagnitudeError0Point3AndNoPhaseError) {
  // A pulse that is not a sine, so that nothing cancels by symmetry.
  Curves s;
  for (int i = 0; i <= 500; ++i) {
    const double t = 2e-4 * i;
    s.t.push_back(t);
    s.m.push_back(std::exp(-40.0 * t) * std::sin(60.0 * t) + 0.2 * t);
    s.c.push_back(1.3 * s.m.back());
  }
  const sim::SpragueGeers r = sim::sprague_geers(s.t, s.m, s.c);
  EXPECT_NEAR(r.magnitude, 0.3, 1e-15);
  EXPECT_NEAR(r.phase, 0.0, 1e-15);  // arccos of the cosine would give ~5e-9 here
  EXPECT_NEAR(r.combined, 0.3, 1e-15);
}

TEST(SpragueGeers, ASineAgainstTheSameSineAQuarterPeriodLaterHasPhaseErrorOneHalf) {
  const Curves s = sines(-kPi / 2.0, 1.0);  // sin(ωt − π/2): shifted by T/4
  const sim::SpragueGeers r = sim::sprague_geers(s.t, s.m, s.c);
  EXPECT_NEAR(r.phase, 0.5, 1e-14);
  EXPECT_NEAR(r.magnitude, 0.0, 1e-14);
  EXPECT_NEAR(r.combined, 0.5, 1e-14);
}

TEST(SpragueGeers, PhaseErrorIsThePhaseAngleOverPi) {
  for (const double phi : {kPi / 3.0, 2.0 * kPi / 3.0, kPi}) {
    const Curves s = sines(phi, 0.5);
    const sim::SpragueGeers r = sim::sprague_geers(s.t, s.m, s.c);
    EXPECT_NEAR(r.phase, phi / kPi, 1e-13) << phi;
    EXPECT_NEAR(r.magnitude, -0.5, 1e-13) << phi;
    EXPECT_NEAR(r.combined, std::hypot(0.5, phi / kPi), 1e-13) << phi;
  }
}

TEST(SpragueGeers, UnevenStepsAreIntegratedByTheTrapezoidalRule) {
  // m = 1 on [0, 1] and c = 2 on [0, 1) but 0 at t = 1 from an uneven grid: I_cc / I_mm by hand.
  const std::vector<double> t{0.0, 0.1, 0.4, 1.0}, m{1.0, 1.0, 1.0, 1.0}, c{2.0, 2.0, 2.0, 0.0};
  // I_mm = 1; I_cc = 4·(0.1 + 0.3 + 0.3) = 2.8; I_mc = 2·(0.1 + 0.3 + 0.3) = 1.4.
  const sim::SpragueGeers r = sim::sprague_geers(t, m, c);
  EXPECT_NEAR(r.magnitude, std::sqrt(2.8) - 1.0, 1e-15);
  EXPECT_NEAR(r.phase, std::acos(1.4 / std::sqrt(2.8)) / kPi, 1e-15);
}

TEST(SpragueGeers, CurvesThatGiveNoPhaseAreRefused) {
  const std::vector<double> t{0.0, 0.1, 0.2}, m{0.0, 1.0, 0.0}, zero{0.0, 0.0, 0.0};
  EXPECT_THROW(sim::sprague_geers(t, m, zero), std::invalid_argument);
  EXPECT_THROW(sim::sprague_geers(t, zero, m), std::invalid_argument);
  EXPECT_THROW(sim::sprague_geers(t, m, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(sim::sprague_geers(std::vector<double>{0.0, 0.1, 0.1}, m, m), std::invalid_argument);
}

}  // namespace
