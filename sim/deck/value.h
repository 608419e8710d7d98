#pragma once
// A YAML value that knows where it came from (file, line, column, key path), which field of the
// deck schema it fills (and so its unit), and the unit system in force. Every accessor either
// returns an SI value or throws sim::InputError pointing at the value.
//
//   Value deck = Value::root(loaded, context);
//   double t_end = deck["solver"]["t_end"].quantity();      // seconds, whatever the deck wrote
//   for (const Value& occ : deck["occupants"].items()) ...
//
// `!include file.yaml` on any mapping or sequence value is followed transparently, relative to
// the file that holds it; errors inside an included file name that file.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/input_file.h"
#include "sim/core/table.h"
#include "sim/core/units.h"
#include "sim/deck/overrides.h"
#include "sim/deck/schema.h"

namespace sim::deck {

// Every file a load reads, in order (for the deck hash and for include cycles).
struct LoadContext {
  struct File {
    std::filesystem::path path;
    std::string content;
  };
  std::vector<File> files;
  // Where files named inside the deck may be read from (nullptr: anywhere).
  const Confinement* confinement = nullptr;
  // Parses `path` (relative paths are taken relative to `from`'s folder; `from` empty: the deck
  // itself or seatsim's own data, not confined), recording it. Throws InputError at `where` (key
  // `key_path`) when it cannot be read (sim/core/input_file.h), is not UTF-8, is not one well-formed
  // document (sim/deck/yaml_structure.h), is empty while `key_path` includes it, or is already in
  // `chain` (the files that include each other down to here: a cycle).
  YAML::Node load(const std::filesystem::path& path, const std::filesystem::path& from,
                  const SourceLocation& where, const std::string& key_path, std::filesystem::path* resolved,
                  const std::vector<std::filesystem::path>& chain = {});
};

class Value {
 public:
  // The top-level mapping of a deck file already parsed into `node`; `overrides` (which must
  // outlive the value) replace the values of the key paths they name (sim/deck/overrides.h).
  static Value root(YAML::Node node, std::filesystem::path file, const Schema& schema, UnitSystem units,
                    LoadContext* context, Overrides* overrides = nullptr);

  const std::string& path() const { return path_; }
  SourceLocation where() const;
  const std::filesystem::path& file() const { return *file_; }
  UnitSystem units() const { return units_; }
  const Field* field() const { return field_; }
  // Where files this value names may be read from (nullptr: anywhere).
  const Confinement* confinement() const { return context_ ? context_->confinement : nullptr; }
  // Checks that the file this string value names (relative to its file's folder) may be read
  // (sim/core/input_file.h) and returns its path.
  std::filesystem::path named_file(std::uintmax_t max_bytes) const;
  // True when the key was written in the deck (false for an absent optional key).
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  // True when written or when the schema gives a default.
  bool available() const { return present() || (field_ && !field_->default_text.empty()); }
  bool is_string() const;  // a scalar that is not a number (for StringOrMap)

  // Child of a mapping (the field must exist in this mapping's schema: a typo in the code fails
  // loudly). Absent keys give a value that is not present() but still knows its default.
  Value operator[](std::string_view key) const;
  // Elements of a list.
  std::vector<Value> items() const;
  // Entries of a dictionary, in file order.
  std::vector<std::pair<std::string, Value>> entries() const;

  std::string text() const;
  bool flag() const;
  long integer() const;
  double number() const;
  double quantity() const;  // SI
  std::optional<double> optional_quantity() const;  // SI; nullopt when absent without default
  Eigen::Vector3d vec3() const;                     // SI
  std::string choice() const;                       // an Enum's value
  Table1D table(Table1D::Outside outside) const;    // x and y in SI
  // The same with the quantities given (a named function whose use decides its units); a
  // table's own `outside:` key, when present, overrides `outside`.
  Table1D table_as(sim::Quantity x, sim::Quantity y, Table1D::Outside outside) const;
  Eigen::Matrix3d rotation() const;                 // R_AB: columns are B's axes in A

  [[noreturn]] void fail(const std::string& message) const;
  // A quantity read from a node below this value (an element of an Any value), in SI.
  double child_quantity(const YAML::Node& n, sim::Quantity q) const;

  const YAML::Node& node() const { return node_; }

  Kind kind() const { return kind_; }
  const Schema* schema() const { return schema_; }

 private:
  Value() = default;
  // A child (key, element or entry) of this value: follows `!include`, picks the unit system.
  Value child(YAML::Node node, std::string path, const Field* field, Kind kind, const Schema* schema) const;
  YAML::Node resolved_node() const;          // node_, or the default when absent
  double within_magnitude(double si, sim::Quantity q, const std::string& what, const YAML::Node& n) const;
  double scalar_quantity(const YAML::Node& n, sim::Quantity q, const std::string& what,
                         const std::optional<Unit>& unit = std::nullopt) const;
  // An annotated value {value: ..., unit: ..., assumed:, note:, source:} -> its value node and unit.
  YAML::Node unwrap(const YAML::Node& n, std::optional<Unit>* unit, sim::Quantity q) const;

  YAML::Node node_;
  Kind kind_ = Kind::Map;           // what this value must be (a list element: the list's element kind)
  std::shared_ptr<const std::filesystem::path> file_;
  std::shared_ptr<const std::vector<std::filesystem::path>> include_chain_;  // files from the root to file_
  std::string path_;
  UnitSystem units_ = UnitSystem::SI;
  const Field* field_ = nullptr;    // the field this value fills (nullptr for the root)
  const Schema* schema_ = nullptr;  // for mappings: the schema of this value's keys
  LoadContext* context_ = nullptr;
  SourceLocation parent_where_;     // where the enclosing mapping is, for absent keys
  Overrides* overrides_ = nullptr;  // the command line's --set, for the deck's own tree only
  bool overridden_ = false;         // this value (or one it is inside) came from --set
};

// Checks the whole tree below `root` against its schema: unknown keys (with a suggestion),
// duplicate keys, required keys, kinds, enums, units and ranges. Throws the first InputError.
void validate(const Value& root);

// A human description of what a field expects, e.g. "a length (in by default, or a string like
// \"12 in\")".
std::string describe_expected(const Field& field, UnitSystem units);

}  // namespace sim::deck
