#include "sim/criteria/cfc_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/core/units.h"

namespace sim {

namespace {

// J211-1 Appendix C: the design frequency is 2.0775 times the class number.
constexpr double kDesignRatio = 2.0775;

// One forward pass of the section over y, in place.
void run_section(const CfcCoefficients& c, std::vector<double>& y) {
  if (y.size() < 3) return;
  // Start at rest on the first value: the padding makes the start-up transient fall outside
  // the kept record.
  double x1 = y[0], x2 = y[0];
  double y1 = y[0], y2 = y[0];
  for (double& v : y) {
    const double x0 = v;
    const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    v = y0;
  }
}

}  // namespace

double cfc_class_hz(Cfc cfc) { return static_cast<double>(static_cast<int>(cfc)); }

std::string cfc_name(Cfc cfc) { return "CFC " + std::to_string(static_cast<int>(cfc)); }

std::optional<Cfc> standard_cfc(int class_number) {
  switch (class_number) {
    case 60: return Cfc::k60;
    case 180: return Cfc::k180;
    case 600: return Cfc::k600;
    case 1000: return Cfc::k1000;
    default: return std::nullopt;
  }
}

Cfc cfc_from_class(int class_number) {
  if (const std::optional<Cfc> c = standard_cfc(class_number)) return *c;
  throw std::invalid_argument("channel frequency class " + std::to_string(class_number) +
                              " is not one of SAE J211's 60, 180, 600, 1000");
}

CfcCoefficients cfc_coefficients(Cfc cfc, double sample_interval) {
  if (!(sample_interval > 0.0) || !std::isfinite(sample_interval))
    throw std::invalid_argument("cfc_coefficients: sample interval must be positive, got " +
                                std::to_string(sample_interval));
  const double w_d = 2.0 * kPi * cfc_class_hz(cfc) * kDesignRatio;
  const double half_angle = w_d * sample_interval / 2.0;
  if (half_angle >= 0.49 * kPi)
    throw std::invalid_argument("cfc_coefficients: " + cfc_name(cfc) + " needs a sample rate above " +
                                std::to_string(4.0 * kDesignRatio * cfc_class_hz(cfc) / 0.98) +
                                " Hz, got " + std::to_string(1.0 / sample_interval) + " Hz");
  const double w_a = std::sin(half_angle) / std::cos(half_angle);
  const double root2 = std::sqrt(2.0);
  const double den = 1.0 + root2 * w_a + w_a * w_a;
  CfcCoefficients c;
  c.a0 = w_a * w_a / den;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (w_a * w_a - 1.0) / den;
  c.b2 = (-1.0 + root2 * w_a - w_a * w_a) / den;
  return c;
}

size_t cfc_pad_samples(Cfc cfc, double sample_interval, size_t n) {
  if (n < 2) return 0;
  const double tau_samples = 1.0 / (kDesignRatio * cfc_class_hz(cfc) * sample_interval);
  const size_t pad = std::max<size_t>(10, static_cast<size_t>(std::ceil(3.0 * tau_samples)));
  return std::min(pad, n - 1);
}

double cfc_gain(Cfc cfc, double sample_interval, double frequency_hz) {
  const double w_d = 2.0 * kPi * cfc_class_hz(cfc) * kDesignRatio;
  const double ratio = std::tan(kPi * frequency_hz * sample_interval) / std::tan(w_d * sample_interval / 2.0);
  const double r2 = ratio * ratio;
  return 1.0 / (1.0 + r2 * r2);  // each pass |H|² = 1/(1 + r⁴); two passes multiply
}

std::vector<double> cfc_filter(std::span<const double> x, double sample_interval, Cfc cfc) {
  const size_t n = x.size();
  if (n < 3) return {x.begin(), x.end()};
  const CfcCoefficients c = cfc_coefficients(cfc, sample_interval);
  const size_t pad = cfc_pad_samples(cfc, sample_interval, n);
  std::vector<double> y(n + 2 * pad);
  for (size_t k = 0; k < pad; ++k) {
    y[pad - 1 - k] = 2.0 * x[0] - x[k + 1];              // odd reflection before the start
    y[pad + n + k] = 2.0 * x[n - 1] - x[n - 2 - k];      // and after the end
  }
  std::copy(x.begin(), x.end(), y.begin() + static_cast<std::ptrdiff_t>(pad));
  run_section(c, y);
  std::reverse(y.begin(), y.end());
  run_section(c, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

double uniform_sample_interval(std::span<const double> time) {
  const size_t n = time.size();
  if (n < 2) throw std::invalid_argument("uniform_sample_interval: need at least 2 samples, got " + std::to_string(n));
  const double dt = (time[n - 1] - time[0]) / static_cast<double>(n - 1);
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("uniform_sample_interval: time does not increase");
  for (size_t i = 1; i < n; ++i) {
    const double step = time[i] - time[i - 1];
    if (std::abs(step - dt) > 1e-3 * dt)
      throw std::invalid_argument("uniform_sample_interval: time step " + std::to_string(step) + " s at sample " +
                                  std::to_string(i) + " differs from the mean " + std::to_string(dt) +
                                  " s; resample first");
  }
  return dt;
}

}  // namespace sim
