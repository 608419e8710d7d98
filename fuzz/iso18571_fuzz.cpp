// Fuzz target "iso18571": the ISO/TS 18571 curve rating, sim::iso18571_rating (resampling onto a
// shared grid, corridor, phase shift, dynamic time warping, slope) and iso18571_rating_uniform.
//
// Input: bytes decoded into two bounded curves (all integers little-endian):
//
//   offset  size  field
//   0       2     reference samples    n_T = 2 + value % 600
//   2       2     comparison samples   n_C = 2 + value % 600
//   4       1     reference step       dt_T = (1 + value % 100) · 0.1 ms
//   5       1     comparison step      dt_C = (1 + value % 100) · 0.1 ms
//   6       1     comparison start     t_C0 = (value − 128) · 0.1 ms  (the reference starts at 0)
//   7       1     mode                 bit 0: rate on the reference grid (rating_uniform, dt_T)
//   8       1     reference scale      s_T = 10^(value % 13 − 6)
//   9       1     comparison scale     s_C = 10^(value % 13 − 6)
//   10      ...   samples, int16 each: n_T of the reference, then n_C of the comparison, each
//                 times s/32767 (so |value| ≤ 10⁶); samples past the end of the input are 0
//
// Curves the rating cannot take must end in std::invalid_argument (iso18571.h); any other
// exception, a crash, a sanitizer report, or a score outside [0, 1] (or NaN) is a finding.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/testdata/iso18571.h"

namespace {

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  unsigned byte() { return pos_ < size_ ? data_[pos_++] : 0u; }
  unsigned u16() {
    const unsigned lo = byte();
    return lo | (byte() << 8);
  }
  int i16() { return static_cast<int16_t>(static_cast<uint16_t>(u16())); }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

void check_score(const char* what, double score) {
  if (!(score >= -1e-12 && score <= 1.0 + 1e-12)) {
    std::fprintf(stderr, "iso18571_fuzz: %s = %.17g is not in [0, 1]\n", what, score);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in(data, size);
  const size_t n_ref = 2 + in.u16() % 600;
  const size_t n_cmp = 2 + in.u16() % 600;
  const double dt_ref = (1 + in.byte() % 100) * 1e-4;
  const double dt_cmp = (1 + in.byte() % 100) * 1e-4;
  const double t0_cmp = (static_cast<int>(in.byte()) - 128) * 1e-4;
  const bool uniform = (in.byte() & 1u) != 0;
  const double scale_ref = std::pow(10.0, static_cast<int>(in.byte() % 13) - 6) / 32767.0;
  const double scale_cmp = std::pow(10.0, static_cast<int>(in.byte() % 13) - 6) / 32767.0;

  std::vector<double> t_ref(n_ref), ref(n_ref), t_cmp(n_cmp), cmp(n_cmp);
  for (size_t k = 0; k < n_ref; ++k) {
    t_ref[k] = static_cast<double>(k) * dt_ref;
    ref[k] = in.i16() * scale_ref;
  }
  for (size_t k = 0; k < n_cmp; ++k) {
    t_cmp[k] = t0_cmp + static_cast<double>(k) * dt_cmp;
    cmp[k] = in.i16() * scale_cmp;
  }

  try {
    sim::CorrelationRating r;
    if (uniform) {
      cmp.resize(n_ref, 0.0);  // one grid: the comparison is cut or padded to the reference's length
      r = sim::iso18571_rating_uniform(ref, cmp, dt_ref);
    } else {
      r = sim::iso18571_rating(t_ref, ref, t_cmp, cmp);
    }
    check_score("corridor", r.corridor);
    check_score("phase", r.phase);
    check_score("magnitude", r.magnitude);
    check_score("slope", r.slope);
    check_score("overall", r.overall);
    if (r.grade != sim::iso18571_grade(r.overall)) {
      std::fprintf(stderr, "iso18571_fuzz: grade '%s' for R = %.17g\n", r.grade.c_str(), r.overall);
      std::abort();
    }
  } catch (const std::invalid_argument&) {
    // the documented answer to curves that cannot be rated
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iso18571_fuzz: exception other than std::invalid_argument escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
