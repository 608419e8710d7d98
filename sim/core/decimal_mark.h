#pragma once
// The decimal mark of the numbers in a test's CSV file: a deck's `test_data[i].decimal` or a test
// mapping file's `decimal` (docs/test-data.md 1). European lab exports write 12,5 and separate
// cells with ';'.
#include <string>

namespace sim {

enum class DecimalMark {
  automatic,  // '.' unless the cells are separated by ';' and the first decimal number has a ','
  point,
  comma,
};

// "point" | "comma" | "" (automatic), as the deck spells them.
inline DecimalMark decimal_mark_from_name(const std::string& name) {
  if (name == "comma") return DecimalMark::comma;
  if (name == "point") return DecimalMark::point;
  return DecimalMark::automatic;
}

}  // namespace sim
