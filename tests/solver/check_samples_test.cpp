// `seatsim check` on every sample deck prints the model summary and exits 0.
#include <gtest/gtest.h>

#include "solver_test_util.h"

namespace {

using namespace solver_test;

std::vector<fs::path> decks_below(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && (e.path().extension() == ".yaml" || e.path().extension() == ".yml")) {
      // Included fragments and occupant files are not decks: a deck has a title and a pulse.
      const std::string text = read_text(e.path());
      const bool titled = text.rfind("title:", 0) == 0 || text.find("\ntitle:") != std::string::npos;
      if (titled && text.find("\npulse:") != std::string::npos) out.push_back(e.path());
    }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_check_passes(const std::vector<fs::path>& decks, const std::string& tag) {
  const fs::path dir = fresh_dir("check_" + tag);
  for (const fs::path& deck : decks) {
    const ExeResult r = run_seatsim("check \"" + deck.string() + "\"", dir / "check.log");
    EXPECT_EQ(r.exit_code, 0) << deck << "\n" << r.output;
    // The summary names the deck and describes the pulse (app/model_summary.cpp).
    EXPECT_NE(r.output.find("title:"), std::string::npos) << deck << "\n" << r.output;
    EXPECT_NE(r.output.find("pulse:"), std::string::npos) << deck << "\n" << r.output;
    // A shipped deck's surfaces face their occupants (sim/solver/surface_facing.h): a reversed
    // plane pushes on nobody, and the results hide it.
    EXPECT_EQ(r.output.find("faces away"), std::string::npos) << deck << "\n" << r.output;
  }
}

TEST(CheckSamples, EverySampleDeckChecks) {
  const std::vector<fs::path> decks = decks_below(fs::path(SEATSIM_SOURCE_DIR) / "samples");
  if (decks.empty()) GTEST_SKIP() << "no samples/ folder with decks in this tree";
  expect_check_passes(decks, "samples");
}

TEST(CheckSamples, EveryValidationDeckChecks) {
  const std::vector<fs::path> decks = decks_below(fs::path(SEATSIM_SOURCE_DIR) / "validation");
  if (decks.empty()) GTEST_SKIP() << "no validation/ folder with decks in this tree";
  expect_check_passes(decks, "validation");
}

TEST(CheckSamples, EverySolverTestDeckChecks) {
  const std::vector<fs::path> decks = decks_below(fs::path(SEATSIM_TEST_DATA_DIR) / "solver");
  ASSERT_FALSE(decks.empty());
  expect_check_passes(decks, "solver_data");
}

}  // namespace
