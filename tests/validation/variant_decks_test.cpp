// Tests tools/validation/variant_decks.cpp: the decks of validation/ are their samples but for the
// keys each declares (include files followed), and the comparison finds an undeclared change.
#include "tools/validation/variant_decks.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace validation {
namespace {

namespace fs = std::filesystem;

TEST(VariantDecks, EachDiffersFromItsSampleOnlyWhereItSays) {
  for (const VariantDeck& v : variant_decks()) {
    const std::vector<std::string> found =
        deck_differences(fs::path(SEATSIM_SOURCE_DIR) / v.deck, fs::path(SEATSIM_SOURCE_DIR) / v.base);
    for (const std::string& path : found)
      EXPECT_TRUE(std::any_of(v.changes.begin(), v.changes.end(), [&](const std::string& p) { return path_matches(path, p); }))
          << v.deck << " differs from " << v.base << " at " << path << ", which it does not declare";
    for (const std::string& pattern : v.changes)
      EXPECT_TRUE(std::any_of(found.begin(), found.end(), [&](const std::string& p) { return path_matches(p, pattern); }))
          << v.deck << " declares a change at " << pattern << " that it does not make";
  }
}

TEST(VariantDecks, TheComparisonFollowsIncludesAndFindsEveryChange) {
  const fs::path dir = fs::temp_directory_path() / ("seatsim_variant_" + std::to_string(getpid()));
  fs::create_directories(dir / "parts");
  std::ofstream(dir / "parts" / "seat.yaml") << "coupling: quasi_static\nelements:\n  - {id: 1, elastic: true}\n  - {id: 2, elastic: true}\n";
  std::ofstream(dir / "base.yaml") << "title: a\nseat: !include parts/seat.yaml\nsolver: {dt_max: 1.0e-4, integrator: bs3}\n";
  std::ofstream(dir / "same.yaml")
      << "title: a\nseat:\n  coupling: quasi_static\n  elements: [{id: 1, elastic: true}, {id: 2, elastic: true}]\nsolver: {integrator: bs3, dt_max: 1.0e-4}\n";
  std::ofstream(dir / "changed.yaml")
      << "title: b\nseat:\n  coupling: dynamic\n  elements: [{id: 1}, {id: 2, elastic: true}]\nsolver: {integrator: bs3, dt_max: 5.0e-5}\nextra: 1\n";
  const std::vector<std::string> none = deck_differences(dir / "same.yaml", dir / "base.yaml");
  const std::vector<std::string> some = deck_differences(dir / "changed.yaml", dir / "base.yaml");
  fs::remove_all(dir);
  EXPECT_TRUE(none.empty()) << none.front();
  EXPECT_EQ(some, (std::vector<std::string>{"extra", "seat.coupling", "seat.elements[0].elastic", "solver.dt_max", "title"}));
}

// "[*]" stands for one list index, and nothing else is a wildcard.
TEST(VariantDecks, PathPatternsMatchAnyIndex) {
  const struct {
    const char* path;
    bool matches;
  } cases[] = {{"seat.elements[12].elastic", true}, {"seat.elements[3].elastic", true}, {"seat.elements[12].material", false},
               {"seat.elements", false}, {"seat.elements[12].elastic2", false}};
  for (const auto& c : cases) EXPECT_EQ(path_matches(c.path, "seat.elements[*].elastic"), c.matches) << c.path;
  EXPECT_TRUE(path_matches("solver.dt_max", "solver.dt_max"));
  EXPECT_FALSE(path_matches("solver.dt_max2", "solver.dt_max"));
}

}  // namespace
}  // namespace validation
