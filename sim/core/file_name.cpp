#include "sim/core/file_name.h"

#include <cstdio>

namespace sim {
namespace {

bool name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '+' || c == '.';
}

// "'/'" for a printable character, "byte 0x0A" for any other.
std::string show(char c) {
  if (c > ' ' && c < 127) return std::string("'") + c + "'";
  char hex[16];
  std::snprintf(hex, sizeof hex, "byte 0x%02X", static_cast<unsigned char>(c));
  return hex;
}

}  // namespace

std::optional<std::string> name_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (name.size() > kMaxNameLength)
    return "it has " + std::to_string(name.size()) + " characters, more than " + std::to_string(kMaxNameLength);
  if (name[0] == '.' || name[0] == '-') return "it starts with " + show(name[0]);
  for (size_t i = 0; i < name.size(); ++i)
    if (!name_character(name[i])) return "character " + std::to_string(i + 1) + " is " + show(name[i]);
  return std::nullopt;
}

bool lies_inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p)
    if (p == path.end() || *p != *f) return false;
  return true;
}

}  // namespace sim
