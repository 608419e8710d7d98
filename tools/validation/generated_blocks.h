#pragma once
// The generated parts of a Markdown document: each stands between two marker comments,
//   <!-- generated:NAME begin ... -->
//   ...the generated lines...
//   <!-- generated:NAME end -->
// The text after NAME on the begin line is free (a note for readers); the markers themselves and
// everything outside them are never rewritten.
#include <string>
#include <string_view>
#include <vector>

namespace validation {

struct GeneratedBlock {
  std::string name;
  size_t begin = 0, end = 0;  // the block's content: text[begin, end), from the line after the begin marker
  size_t line = 0;            // 1-based line of the begin marker
};

// The blocks of `text` in order. Throws std::runtime_error naming the line for a begin without its
// end, an end without its begin, a nested block or a name given twice.
std::vector<GeneratedBlock> generated_blocks(std::string_view text);

// `text` with the content of block `name` replaced by `content` (which ends with a newline).
// Throws std::runtime_error when there is no such block.
std::string replace_block(std::string_view text, std::string_view name, std::string_view content);

}  // namespace validation
