#pragma once
// The closed-form DRI of a half-sine seat acceleration z̈ = A sin(π t / T) on [0, T], zero after:
// the damped oscillator's forced response (particular + homogeneous) to T, then free vibration
// (docs/criteria.md §5). An oracle for tests/criteria (dri()) and tests/samples (a run's seat pan).
#include <cmath>

#include "sim/core/units.h"
#include "sim/criteria/dri.h"

namespace dri_test {

// δ(t) of the model for the half-sine, m.
inline double half_sine_delta(double A, double T, const sim::DriModel& m, double time) {
  const double w = m.natural_frequency, z = m.damping_ratio, wd = w * std::sqrt(1.0 - z * z), W = sim::kPi / T;
  const double den = std::pow(w * w - W * W, 2) + std::pow(2 * z * w * W, 2);
  auto particular = [&](double x, double& d, double& v) {
    d = A * ((w * w - W * W) * std::sin(W * x) - 2 * z * w * W * std::cos(W * x)) / den;
    v = A * W * ((w * w - W * W) * std::cos(W * x) + 2 * z * w * W * std::sin(W * x)) / den;
  };
  auto free = [&](double d0, double v0, double x, double& d, double& v) {
    const double e = std::exp(-z * w * x), b = (v0 + z * w * d0) / wd;
    d = e * (d0 * std::cos(wd * x) + b * std::sin(wd * x));
    v = e * ((-z * w * d0 + wd * b) * std::cos(wd * x) + (-z * w * b - wd * d0) * std::sin(wd * x));
  };
  double dp0, vp0;
  particular(0.0, dp0, vp0);
  const double x = std::min(time, T);
  double dp, vp, dh, vh;
  particular(x, dp, vp);
  free(-dp0, -vp0, x, dh, vh);  // homogeneous part cancels the particular solution's start
  if (time <= T) return dp + dh;
  double d, v;
  free(dp + dh, vp + vh, time - T, d, v);
  return d;
}

struct Peak {
  double dri = 0.0;  // ω_n² δ_max / g
  double time = 0.0;  // s
};

// The largest DRI over [0, t_max]: a dense scan (10 µs), then golden-section refinement.
inline Peak half_sine_dri(double A, double T, const sim::DriModel& m, double t_max = 0.3) {
  double best_t = 0.0, best = -1.0;
  for (int k = 0; k * 1e-5 <= t_max; ++k) {
    const double d = half_sine_delta(A, T, m, k * 1e-5);
    if (d > best) best = d, best_t = k * 1e-5;
  }
  double lo = best_t - 1e-5, hi = best_t + 1e-5;
  for (int i = 0; i < 100; ++i) {
    const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
    if (half_sine_delta(A, T, m, m1) > half_sine_delta(A, T, m, m2)) hi = m2; else lo = m1;
  }
  const double t = 0.5 * (lo + hi);
  return {m.natural_frequency * m.natural_frequency * half_sine_delta(A, T, m, t) / m.gravity, t};
}

}  // namespace dri_test
