#include "sim/deck/overrides.h"

#include <algorithm>

#include "sim/core/error.h"

namespace sim::deck {
namespace {

const SourceLocation kCommandLine{"--set", 0, 0};

bool is_index(const std::string& segment) {
  return !segment.empty() && std::all_of(segment.begin(), segment.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Override parse(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(kCommandLine, "", "expected key.path=value, found '" + assignment + "'");
  Override o;
  o.path = key_path_of(assignment.substr(0, eq));
  o.written = assignment.substr(eq + 1);
  try {
    o.node = YAML::Load(o.written);
  } catch (const YAML::Exception& e) {
    throw InputError(kCommandLine, o.path, "expected a value written as in a deck, found '" + o.written + "' (" + e.msg + ")");
  }
  return o;
}

}  // namespace

std::string key_path_of(const std::string& dotted) {
  std::string out;
  size_t begin = 0;
  while (begin <= dotted.size()) {
    const size_t end = std::min(dotted.find('.', begin), dotted.size());
    const std::string segment = dotted.substr(begin, end - begin);
    if (segment.empty()) throw InputError(kCommandLine, dotted, "expected a key path like solver.t_end or occupants.0.place");
    out += is_index(segment) ? "[" + segment + "]" : (out.empty() ? "" : ".") + segment;
    begin = end + 1;
  }
  return out;
}

Overrides::Overrides(const std::vector<std::string>& assignments) {
  // Sorted and deduplicated before parsing: assigning a YAML::Node writes through to the node it
  // refers to, so nodes must not be moved around by a sort.
  std::vector<std::pair<std::string, std::string>> latest;  // key path, assignment
  for (const std::string& a : assignments) {
    const std::string path = key_path_of(a.substr(0, a.find('=')));
    std::erase_if(latest, [&](const auto& earlier) { return earlier.first == path; });
    latest.emplace_back(path, a);
  }
  std::sort(latest.begin(), latest.end());
  items_.reserve(latest.size());
  for (const auto& [path, a] : latest) items_.push_back(parse(a));
}

const Override* Overrides::take(const std::string& path) {
  for (Override& o : items_)
    if (o.path == path) {
      o.used = true;
      return &o;
    }
  return nullptr;
}

const Override* Overrides::peek(const std::string& path) const {
  for (const Override& o : items_)
    if (o.path == path) return &o;
  return nullptr;
}

}  // namespace sim::deck
