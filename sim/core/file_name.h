#pragma once
// Names that a deck gives (occupants, views, belts, contacts, segments, joints...) become parts of
// file names (frames/<view>/, channels/<occupant>_accel.csv) and of channel names (CSV headers,
// summary.json). So they are plain words: ASCII letters, digits, '_', '-', '+' and '.', not
// starting with '.' or '-', at most kMaxNameLength characters. No separator, "..", blank, comma,
// bracket, NUL or control character can reach a path or a header (docs/robustness.md, "Names").
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sim {

inline constexpr std::size_t kMaxNameLength = 64;

// Why `name` cannot be such a name ("it is empty", "character 3 is '/'"), or nullopt if it can.
std::optional<std::string> name_problem(std::string_view name);

// True when `path` is `folder` or below it, compared component by component (both already
// resolved: canonical, or lexically normal and absolute).
bool lies_inside(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace sim
