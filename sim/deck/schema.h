#pragma once
// The deck format as data. One table of fields per mapping drives three things, so they cannot
// drift apart: validation of a deck (unknown keys, types, ranges, required keys), the unit of
// every number (each field names its Quantity), and the generated reference (docs/deck.md and
// docs/deck.schema.json, written by `seatsim schema`).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/units.h"

namespace sim::deck {

enum class Kind {
  String,
  Bool,
  Integer,
  Number,     // a plain dimensionless number
  Quantity,   // a number in the deck's default unit for `quantity`, or a string "12 in"
  Enum,       // one of `choices`
  Vec3,       // [x, y, z], each a Quantity of `quantity`
  Table,      // piecewise-linear y(x): [[x, y], ...] or {x: [...], y: [...], x_unit:, y_unit:}
  List,       // a sequence of `element` (a Map of `schema` unless element is a scalar kind)
  Map,        // a mapping described by `schema`
  Dictionary, // a mapping of free names to values of `element` (Map of `schema` or a scalar kind)
  StringOrMap, // a string (standard name or file path) or a Map of `schema`
  Rotation,    // {rotations: [[axis, angle], ...]} | {matrix: [[...], [...], [...]]} | {euler_zyx: [ψ, θ, φ]}
  Any          // documentation kept with the data (notes, derivations); not read by seatsim
};

struct Schema;

struct Field {
  std::string key;
  Kind kind = Kind::String;
  std::string doc;
  bool required = false;
  std::string default_text;           // as a deck would write it, e.g. "0.005 s", "left"; empty: none
  sim::Quantity quantity = sim::Quantity::Dimensionless;   // Quantity, Vec3, List/Dictionary of Quantity, Table y
  sim::Quantity x_quantity = sim::Quantity::Time;          // Table x
  std::vector<std::string> choices;   // Enum
  const Schema* schema = nullptr;     // Map, List of Map, Dictionary of Map, StringOrMap
  Kind element = Kind::Map;           // List and Dictionary elements
  std::optional<double> min;          // lower bound in SI (Quantity, Number, Integer, List elements)
  bool min_exclusive = false;         // min is a strict bound (a mass must be > 0)
  std::optional<double> max;          // upper bound in SI
  bool allow_include = true;          // the value may be `!include file.yaml`
  bool identifier = false;            // String: a name that becomes part of file and channel names
                                      // (sim/core/file_name.h says which characters)
};

struct Schema {
  std::string name;  // "occupant", shown in docs and in messages
  std::string doc;
  std::vector<Field> fields;

  const Field* find(std::string_view key) const;
  // The field key closest to `key` (edit distance), if close enough to be a likely typo.
  std::optional<std::string> suggest(std::string_view key) const;
};

// The whole deck, rooted at the top-level mapping.
const Schema& deck_schema();
// An occupant data file (data/occupants/*.yaml): {occupant: <occupant_definition>}.
const Schema& occupant_file_schema();
// A test mapping file (`seatsim report OUT --test FILE --map MAPFILE`): {channels: [{test, sim}]},
// the channels of one test_data entry.
const Schema& test_map_file_schema();

// Edit distance (Levenshtein), used for "did you mean" suggestions.
size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, if close enough to be a likely typo: at most a third of the
// longer word away (and at least one edit is allowed). Ties go to the earlier candidate.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace sim::deck
