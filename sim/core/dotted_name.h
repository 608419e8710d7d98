#pragma once
// Channel names are dotted paths ("center.head.accel.x", "belt.lap.lap.force"): their parts, for
// the readers that tell a channel's role or its ISO/TS 13499 code from its name.
#include <sstream>
#include <string>
#include <vector>

namespace sim {

// "a.b.c" -> {"a", "b", "c"}; "" -> {}.
inline std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, '.')) out.push_back(part);
  return out;
}

}  // namespace sim
