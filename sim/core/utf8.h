#pragma once
// UTF-8 validation of text read from files (decks, test data).
//
//   first_invalid_utf8(text) → byte offset of the first ill-formed sequence, or nullopt
//
// Well-formed means RFC 3629 / Unicode 15 table 3-7: no overlong forms (C0, C1, E0 80..9F,
// F0 80..8F), no surrogates (ED A0..BF), nothing above U+10FFFF (F4 90.., F5..FF), no stray
// continuation bytes, no sequence cut short. A NUL byte is counted as invalid too: it is legal
// UTF-8 but never legitimate in a text input file, and it ends C strings in libraries downstream.
#include <cstddef>
#include <optional>
#include <string_view>

namespace sim {

// The offset (0-based) of the byte that starts the first ill-formed sequence: the lead byte of
// a bad or truncated multi-byte sequence, or the stray byte itself (NUL, continuation, F5..FF).
// nullopt when the whole text is valid and NUL-free. Linear in text.size().
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// The 1-based line on which byte `offset` of `text` lies ('\n' ends a line). Linear in offset.
int line_at_offset(std::string_view text, std::size_t offset);

}  // namespace sim
