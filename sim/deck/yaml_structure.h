#pragma once
// What yaml-cpp accepts but a deck must not hold, found in one pass over the parser's events
// before the text becomes nodes:
//   - a second document in one file (yaml-cpp's Load keeps the first and drops the rest);
//   - a key written twice in one mapping (yaml-cpp keeps one silently), in any mapping, also the
//     free-named ones (joint lists, occupant positions) that the schema cannot check;
//   - an alias inside the collection it names (`&a [*a]`: a node that contains itself);
//   - more nodes than kMaxYamlNodes once aliases are expanded (a few lines of aliases can stand
//     for billions of nodes, and validation visits each).
// Each is an InputError at the line and column of the offending event.
#include <filesystem>
#include <string>
#include <string_view>

namespace sim::deck {

inline constexpr long kMaxYamlNodes = 2'000'000;  // nodes of one file, aliases expanded

// Throws InputError naming `file`, the line and column, and the key path (below `key_prefix`,
// the key path of the include that brought the file in).
void check_yaml_structure(std::string_view text, const std::filesystem::path& file, const std::string& key_prefix);

}  // namespace sim::deck
