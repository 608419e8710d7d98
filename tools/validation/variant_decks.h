#pragma once
// The decks of validation/: each is a sample with a few keys changed (another integrator, the
// seat's mass, elastic-plastic members, another step cap), committed so that anyone can rerun
// it. What keeps them the sample's otherwise: each declares its sample and the key paths it may
// change, and tests/validation checks that the two decks, with their !include files followed,
// differ there and nowhere else. A change to the sample that its variants do not follow fails
// that test instead of leaving docs/validation.md comparing unlike runs.
#include <filesystem>
#include <string>
#include <vector>

namespace validation {

struct VariantDeck {
  std::string deck;                  // in the source tree: "validation/cami-a83-085-dopri5.yaml"
  std::string base;                  // the sample it varies: "samples/cami-a83-085/deck.yaml"
  std::vector<std::string> changes;  // key paths, "*" for any list index: "seat.elements[*].elastic"
};

const std::vector<VariantDeck>& variant_decks();

// The key paths at which two YAML files differ once every `!include file` is replaced by that
// file (relative to the file holding it): "solver.dt_max", "seat.elements[3].elastic" (a key on
// one side only), "occupants" (lists of different lengths). Throws YAML::Exception for a file
// that cannot be read or parsed.
std::vector<std::string> deck_differences(const std::filesystem::path& a, const std::filesystem::path& b);

// Whether a key path matches a pattern whose "[*]" stands for any list index.
bool path_matches(const std::string& path, const std::string& pattern);

}  // namespace validation
