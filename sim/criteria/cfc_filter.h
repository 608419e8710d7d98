#pragma once
// SAE J211-1 channel frequency class (CFC) filters: the four-pole phaseless Butterworth of
// J211-1 (Rev. 1995 and later) Appendix C, i.e. one second-order section run forward and then
// backward over the data.
//
// A CFC is a class number, not a frequency: CFC 1000 has its passband edge F_H at 1000 Hz but its
// -3 dB point near 1650 Hz. The `Cfc` type keeps the two apart; cfc_class_hz() gives F_H in Hz.
//
// Appendix C (T = sample interval, s):
//   ω_d = 2π · CFC · 2.0775          (rad/s; the prewarped design frequency)
//   ω_a = sin(ω_d T/2) / cos(ω_d T/2) = tan(ω_d T/2)
//   a0 = ω_a² / (1 + √2 ω_a + ω_a²),  a1 = 2 a0,  a2 = a0
//   b1 = −2 (ω_a² − 1) / (1 + √2 ω_a + ω_a²)
//   b2 = (−1 + √2 ω_a − ω_a²) / (1 + √2 ω_a + ω_a²)
//   y[n] = a0 x[n] + a1 x[n−1] + a2 x[n−2] + b1 y[n−1] + b2 y[n−2]
//
// End treatment (J211 leaves it open): before the forward pass the record is extended at each end
// by an odd reflection about its end sample (x[−k] = 2 x[0] − x[k]), which keeps the end value
// and slope, so a record that starts with an offset or a slope does not ring. The padding is
// cfc_pad_samples() long; the padded part is dropped after the backward pass.
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sim {

enum class Cfc : int { k60 = 60, k180 = 180, k600 = 600, k1000 = 1000 };

// F_H of the class, Hz (60, 180, 600, 1000).
double cfc_class_hz(Cfc cfc);
// "CFC 600".
std::string cfc_name(Cfc cfc);
// 60 -> Cfc::k60 ...; throws std::invalid_argument for any other number.
Cfc cfc_from_class(int class_number);
// The same, empty for a number that is not a J211 class (a file's own class may be anything).
std::optional<Cfc> standard_cfc(int class_number);

// One pass of the J211 second-order section.
struct CfcCoefficients {
  double a0 = 0.0, a1 = 0.0, a2 = 0.0;  // feed-forward
  double b1 = 0.0, b2 = 0.0;            // feedback (J211 sign: y[n] = ... + b1 y[n-1] + b2 y[n-2])
};

// (cfc, T) -> the Appendix C coefficients. Throws std::invalid_argument when T is not positive or
// the sample rate is too low for the class (ω_d T/2 must stay below 0.49 π, i.e. 1/T > 4.24 · CFC).
CfcCoefficients cfc_coefficients(Cfc cfc, double sample_interval);

// Padding used at each end, samples: about three time constants of the section at its design
// frequency (3 / (2.0775 · CFC · T)), at least 10, at most n − 1.
size_t cfc_pad_samples(Cfc cfc, double sample_interval, size_t n);

// Gain |H(f)| of the whole forward-backward filter at frequency f (Hz), away from the ends:
// 1 / (1 + (tan(π f T) / tan(ω_d T/2))⁴). The phase is zero.
double cfc_gain(Cfc cfc, double sample_interval, double frequency_hz);

// x sampled every T -> x filtered. Needs uniform sampling (the caller resamples otherwise).
// Records shorter than 3 samples are returned unchanged.
std::vector<double> cfc_filter(std::span<const double> x, double sample_interval, Cfc cfc);

// Sample interval of a time column, s: (t_back − t_front)/(n − 1). Throws std::invalid_argument
// naming the first offending index when the spacing is not uniform to 0.1 % of the mean step (J211
// filtering and the criteria assume a uniform record) or fewer than 2 samples are given.
double uniform_sample_interval(std::span<const double> time);

}  // namespace sim
