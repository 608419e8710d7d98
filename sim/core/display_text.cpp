#include "sim/core/display_text.h"

namespace sim {

namespace {

// Bytes of the character that starts at text[i]: its lead byte and the continuation bytes
// (10xxxxxx) after it, at most 4 in all.
std::size_t character_length(std::string_view text, std::size_t i) {
  std::size_t n = 1;
  while (n < 4 && i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) ++n;
  return n;
}

}  // namespace

std::string shorten_for_display(std::string_view text, std::size_t max_chars) {
  if (max_chars == 0) return {};
  std::size_t i = 0, chars = 0, keep = 0;  // keep: bytes of the first max_chars − 1 characters
  while (i < text.size()) {
    if (chars == max_chars - 1) keep = i;
    if (chars == max_chars) return std::string(text.substr(0, keep)) + "\u2026";
    i += character_length(text, i);
    ++chars;
  }
  return std::string(text);
}

}  // namespace sim
