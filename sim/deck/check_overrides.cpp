// Why an override was not read: its key path is walked through the deck as the schema describes
// it, and the first step that leads nowhere is the message.
#include <variant>

#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

using Step = std::variant<std::string, size_t>;  // a key, or an element index

std::vector<Step> steps_of(const std::string& key_path) {
  std::vector<Step> steps;
  size_t i = 0;
  while (i < key_path.size()) {
    if (key_path[i] == '.') ++i;
    if (key_path[i] == '[') {
      const size_t close = key_path.find(']', i);
      steps.emplace_back(static_cast<size_t>(std::stoul(key_path.substr(i + 1, close - i - 1))));
      i = close + 1;
    } else {
      const size_t end = std::min(key_path.find_first_of(".[", i), key_path.size());
      steps.emplace_back(key_path.substr(i, end - i));
      i = end;
    }
  }
  return steps;
}

bool is_mapping(const Value& v) {
  return v.schema() && (v.kind() == Kind::Map || v.kind() == Kind::StringOrMap);
}

// Where `step` leads from `v`, or the reason it leads nowhere.
std::variant<Value, std::string> follow(const Value& v, const Step& step) {
  const std::string here = v.path().empty() ? "the deck" : "'" + v.path() + "'";
  if (!v.path().empty() && !v.present())
    return here + " is not written in the deck (a --set changes a value inside what the deck writes; set the whole of " +
           here + " instead)";
  if (const size_t* index = std::get_if<size_t>(&step)) {
    if (v.kind() != Kind::List) return here + " is not a list of items (a value, list or table read as a whole); set all of it";
    const std::vector<Value> items = v.items();
    if (*index >= items.size())
      return "no element " + std::to_string(*index) + ": " + here + " has " + std::to_string(items.size());
    return items[*index];
  }
  const std::string& key = std::get<std::string>(step);
  if (v.kind() == Kind::Dictionary) {
    for (const auto& [name, entry] : v.entries())
      if (name == key) return entry;
    return "no entry '" + key + "' in " + here;
  }
  if (!is_mapping(v)) return here + " is read as a whole (a value, list or table), it has no key '" + key + "'; set all of it";
  if (!v.schema()->find(key)) {
    std::string message = "unknown key '" + key + "' in " + v.schema()->name;
    if (auto s = v.schema()->suggest(key)) message += "; did you mean '" + *s + "'?";
    return message;
  }
  return v[key];
}

std::string why_unread(const Value& deck, const std::string& key_path) {
  Value v = deck;
  for (const Step& step : steps_of(key_path)) {
    auto next = follow(v, step);
    if (const std::string* reason = std::get_if<std::string>(&next)) return *reason;
    v = std::get<Value>(next);
  }
  return "not read on its own (it is part of a value read as a whole; set that value instead)";
}

}  // namespace

void check_overrides_read(const Value& deck, const Overrides& overrides) {
  for (const Override& o : overrides.items())
    if (!o.used) throw InputError({"--set", 0, 0}, o.path, why_unread(deck, o.path));
}

}  // namespace sim::deck
