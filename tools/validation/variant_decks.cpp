#include "tools/validation/variant_decks.h"

#include <yaml-cpp/yaml.h>

#include <set>

namespace validation {

const std::vector<VariantDeck>& variant_decks() {
  static const std::vector<VariantDeck> all{
      {"validation/cami-a83-085-dopri5.yaml", "samples/cami-a83-085/deck.yaml",
       {"title", "solver.integrator", "solver.rtol", "solver.atol"}},
      {"validation/cami-a83-085-dopri5-half-step.yaml", "samples/cami-a83-085/deck.yaml",
       {"title", "solver.integrator", "solver.rtol", "solver.atol", "solver.dt_max"}},
      {"validation/cami-a83-085-dynamic.yaml", "samples/cami-a83-085/deck.yaml", {"title", "seat.coupling"}},
      {"validation/cami-a83-085-dynamic-half-step.yaml", "samples/cami-a83-085/deck.yaml",
       {"title", "seat.coupling", "solver.dt_max"}},
      {"validation/cami-a83-085-plastic.yaml", "samples/cami-a83-085/deck.yaml", {"title", "seat.elements[*].elastic"}},
      {"validation/helicopter-troop-seat-0.25ms.yaml", "samples/helicopter-troop-seat/deck.yaml", {"title", "solver.dt_max"}},
      {"validation/helicopter-troop-seat-0.05ms.yaml", "samples/helicopter-troop-seat/deck.yaml", {"title", "solver.dt_max"}},
  };
  return all;
}

namespace {

// A node with its !include followed, and the folder its own includes are relative to.
struct Located {
  YAML::Node node;
  std::filesystem::path folder;
};

Located followed(const YAML::Node& node, const std::filesystem::path& folder) {
  if (node.Tag() != "!include" || !node.IsScalar()) return {node, folder};
  const std::filesystem::path file = folder / node.as<std::string>();
  return followed(YAML::LoadFile(file.string()), file.parent_path());
}

void differences(const Located& a0, const Located& b0, const std::string& path, std::vector<std::string>& out) {
  const Located a = followed(a0.node, a0.folder), b = followed(b0.node, b0.folder);
  if (a.node.Type() != b.node.Type()) {
    out.push_back(path);
    return;
  }
  if (a.node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : a.node) keys.insert(kv.first.as<std::string>());
    for (const auto& kv : b.node) keys.insert(kv.first.as<std::string>());
    for (const std::string& k : keys) {
      const std::string at = path.empty() ? k : path + "." + k;
      if (!a.node[k] || !b.node[k])
        out.push_back(at);
      else
        differences({a.node[k], a.folder}, {b.node[k], b.folder}, at, out);
    }
  } else if (a.node.IsSequence()) {
    if (a.node.size() != b.node.size()) {
      out.push_back(path);
      return;
    }
    for (size_t i = 0; i < a.node.size(); ++i)
      differences({a.node[i], a.folder}, {b.node[i], b.folder}, path + "[" + std::to_string(i) + "]", out);
  } else if (a.node.IsScalar() && a.node.Scalar() != b.node.Scalar()) {
    out.push_back(path);
  }
}

}  // namespace

std::vector<std::string> deck_differences(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::vector<std::string> out;
  differences({YAML::LoadFile(a.string()), a.parent_path()}, {YAML::LoadFile(b.string()), b.parent_path()}, "", out);
  return out;
}

bool path_matches(const std::string& path, const std::string& pattern) {
  size_t p = 0, q = 0;
  while (q < pattern.size()) {
    if (pattern.compare(q, 3, "[*]") == 0) {
      if (p >= path.size() || path[p] != '[') return false;
      const size_t close = path.find(']', p);
      if (close == std::string::npos) return false;
      p = close + 1;
      q += 3;
    } else {
      if (p >= path.size() || path[p] != pattern[q]) return false;
      ++p, ++q;
    }
  }
  return p == path.size();
}

}  // namespace validation
