#pragma once
// The phase part of ISO/TS 18571: the shift of a comparison curve C against a reference T, by
// at most max_shift samples either way, that maximises the Pearson correlation of the parts that
// overlap. A left shift (C moved earlier) is tried before the right one at each size and a tie
// keeps the smaller shift; shift 0 is the start.
//
// Each trial costs one dot product: both curves are centred on their own means once (which leaves
// every correlation unchanged) and the overlap's sums and sums of squares come from prefix sums,
// so the search is O(N·max_shift) multiply-adds instead of the direct two-pass form's five.
#include <cstddef>
#include <span>

namespace sim {

// > 0: C moved left (earlier) by that many samples, so C lagged T; < 0: moved right; 0: not moved.
long best_pearson_shift(std::span<const double> reference, std::span<const double> comparison, std::size_t max_shift);

}  // namespace sim
