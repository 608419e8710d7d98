#pragma once
// Text shown on a page or a frame, cut to a stated length: a deck title or description can be
// any length, but a heading cannot. The full text stays in summary.json and recording.json.
#include <cstddef>
#include <string>
#include <string_view>

namespace sim {

// Most characters of the deck title (and subtitle) shown on report pages and frame annotations.
inline constexpr std::size_t kMaxShownTitleChars = 200;

// `text` when it has at most `max_chars` characters (UTF-8 code points), else its first
// max_chars − 1 characters and "…" (U+2026): max_chars characters in all. Cuts only between
// characters; a byte that is not valid UTF-8 counts as one character. Linear in the length of
// the part kept.
std::string shorten_for_display(std::string_view text, std::size_t max_chars = kMaxShownTitleChars);

}  // namespace sim
