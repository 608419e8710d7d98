#include "sim/core/utf8.h"

#include <algorithm>

namespace sim {

namespace {

// The allowed range of the second byte after a lead byte (table 3-7 of the Unicode standard);
// later continuation bytes are always 80..BF.
struct LeadRule {
  int length;            // bytes in the sequence, 0: not a lead byte
  unsigned char lo, hi;  // range of the second byte
};

LeadRule rule_for(unsigned char lead) {
  if (lead >= 0xC2 && lead <= 0xDF) return {2, 0x80, 0xBF};
  if (lead == 0xE0) return {3, 0xA0, 0xBF};  // below A0: overlong
  if (lead == 0xED) return {3, 0x80, 0x9F};  // A0..BF: surrogates D800..DFFF
  if (lead >= 0xE1 && lead <= 0xEF) return {3, 0x80, 0xBF};
  if (lead == 0xF0) return {4, 0x90, 0xBF};  // below 90: overlong
  if (lead >= 0xF1 && lead <= 0xF3) return {4, 0x80, 0xBF};
  if (lead == 0xF4) return {4, 0x80, 0x8F};  // 90..BF: above U+10FFFF
  return {0, 0, 0};                          // 80..C1 (stray or overlong), F5..FF
}

}  // namespace

std::optional<std::size_t> first_invalid_utf8(std::string_view text) {
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b >= 0x01 && b <= 0x7F) {
      ++i;
      continue;
    }
    if (b == 0x00) return i;
    const LeadRule r = rule_for(b);
    if (r.length == 0 || i + r.length > n) return i;
    const auto b1 = static_cast<unsigned char>(text[i + 1]);
    if (b1 < r.lo || b1 > r.hi) return i;
    for (int k = 2; k < r.length; ++k) {
      const auto bk = static_cast<unsigned char>(text[i + k]);
      if (bk < 0x80 || bk > 0xBF) return i;
    }
    i += r.length;
  }
  return std::nullopt;
}

int line_at_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

}  // namespace sim
