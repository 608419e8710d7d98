#pragma once
// The precision a run's channels are stored with (channels/*.csv): 10 significant digits, enough
// for every channel's resolution and the same text on every run. What is computed from a
// finished run (`seatsim report OUT --test`) sees these values, so `run` computes the same
// thing from them too: the two then agree to the last bit.
#include <charconv>
#include <string>

namespace sim {

inline constexpr int kStoredDigits = 10;

// `v` as written with kStoredDigits significant digits and read back (both correctly rounded).
inline double as_stored(double v) {
  char buffer[32];
  const std::to_chars_result w = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, kStoredDigits);
  double back = v;
  std::from_chars(buffer, w.ptr, back);
  return back;
}

}  // namespace sim
