#include "tools/validation/generated_blocks.h"

#include <stdexcept>

namespace validation {

namespace {

constexpr std::string_view kOpen = "<!-- generated:";

// "NAME" and whether the line is a begin marker, from a line that starts with kOpen; empty name
// when it is no marker.
struct Marker {
  std::string name;
  bool begin = false;
};
Marker marker_of(std::string_view line) {
  if (line.substr(0, kOpen.size()) != kOpen) return {};
  line.remove_prefix(kOpen.size());
  const size_t space = line.find(' ');
  if (space == std::string_view::npos) return {};
  const std::string_view name = line.substr(0, space), rest = line.substr(space + 1);
  if (rest.substr(0, 5) == "begin") return {std::string(name), true};
  if (rest.substr(0, 3) == "end") return {std::string(name), false};
  return {};
}

}  // namespace

std::vector<GeneratedBlock> generated_blocks(std::string_view text) {
  std::vector<GeneratedBlock> blocks;
  bool open = false;
  size_t start = 0, line = 1;
  while (start < text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const Marker m = marker_of(text.substr(start, end - start));
    const std::string where = "line " + std::to_string(line) + ": ";
    if (!m.name.empty() && m.begin) {
      if (open) throw std::runtime_error(where + "block '" + m.name + "' begins inside block '" + blocks.back().name + "'");
      for (const GeneratedBlock& b : blocks)
        if (b.name == m.name) throw std::runtime_error(where + "block '" + m.name + "' is there twice");
      blocks.push_back({m.name, std::min(end + 1, text.size()), 0, line});
      open = true;
    } else if (!m.name.empty()) {
      if (!open || blocks.back().name != m.name) throw std::runtime_error(where + "block '" + m.name + "' ends without its begin");
      blocks.back().end = start;
      open = false;
    }
    start = end + 1;
    ++line;
  }
  if (open) throw std::runtime_error("line " + std::to_string(blocks.back().line) + ": block '" + blocks.back().name + "' has no end");
  return blocks;
}

std::string replace_block(std::string_view text, std::string_view name, std::string_view content) {
  for (const GeneratedBlock& b : generated_blocks(text))
    if (b.name == name) return std::string(text.substr(0, b.begin)) + std::string(content) + std::string(text.substr(b.end));
  throw std::runtime_error("no generated block '" + std::string(name) + "'");
}

}  // namespace validation
