#pragma once
// Random numbers that are the same on every platform for a given seed: std::mt19937_64's output
// is fixed by the C++ standard, its distributions are not (libstdc++ and libc++ differ), so the
// transforms to uniform and normal variates are written here.
#include <cstdint>
#include <random>

namespace sim::study {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1): the top 53 bits of one draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Standard normal, by Box-Muller from two uniform draws (the second variate is not kept, so a
  // stream of draws does not depend on how many normals were asked for before).
  double normal();
  // An integer in [0, n), for shuffles.
  std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>(uniform() * static_cast<double>(n)); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sim::study
