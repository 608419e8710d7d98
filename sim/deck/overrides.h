#pragma once
// Command-line overrides of deck values (`seatsim run DECK --set solver.t_end=0.05`): each names a
// key path and a value written as in the deck (YAML, so `80 kg`, `[0, 0, 0.3]` and an annotated
// mapping all work). They are applied as the deck is read, below `!include`s too: the value a key
// path would have had is replaced by the override before validation, so an override is checked
// exactly as the deck is (same expected/found messages, at "--set" instead of a line). A path
// segment that is a number is an element index: `occupants.0.place` is the key path
// `occupants[0].place` (which may also be written as such).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace sim::deck {

struct Override {
  std::string path;     // the key path as messages write it: occupants[0].place
  std::string written;  // the value as given
  YAML::Node node;      // the value parsed as YAML
  bool used = false;    // read by the deck's validation
};

class Overrides {
 public:
  // "key.path=value" each; a later override of the same path replaces an earlier one. Throws
  // InputError at "--set" when an assignment has no '=' or no key path, or its value is not YAML.
  explicit Overrides(const std::vector<std::string>& assignments);

  bool empty() const { return items_.empty(); }
  // The override of `path` (marked used), or nullptr.
  const Override* take(const std::string& path);
  // The override of `path` without marking it, or nullptr (for keys read before validation).
  const Override* peek(const std::string& path) const;
  // Sorted by key path: the same set of overrides in any order is the same deck.
  const std::vector<Override>& items() const { return items_; }

 private:
  std::vector<Override> items_;
};

// "occupants.0.place" -> "occupants[0].place".
std::string key_path_of(const std::string& dotted);

}  // namespace sim::deck
