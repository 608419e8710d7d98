// The generated tables of docs/validation.md are what the code gives now (issue 16 item 8): each
// block's decks are run (tools/validation/blocks.cpp) and the committed table compared with the
// regenerated one within each figure's tolerance (tools/validation/tolerances.h). A failure names
// every stale line; `bash scripts/validate.sh` rewrites the tables, to be reviewed and committed
// with the change that moved them. One test a block, so that ctest runs them side by side.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tools/validation/blocks.h"
#include "tools/validation/generated_blocks.h"
#include "tools/validation/stale_figures.h"

namespace validation {
namespace {

namespace fs = std::filesystem;

class CommittedTable : public ::testing::TestWithParam<std::string> {};

TEST_P(CommittedTable, IsWhatTheRunsGiveNow) {
  std::ifstream in(fs::path(SEATSIM_SOURCE_DIR) / kDocument);
  ASSERT_TRUE(in) << kDocument;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const fs::path scratch = fs::temp_directory_path() / ("seatsim_validation_" + GetParam() + "_" + std::to_string(getpid()));
  FigureText now;
  {
    DeckRuns runs(SEATSIM_EXE, SEATSIM_SOURCE_DIR, scratch);
    now = block(GetParam()).generate(runs);
  }
  fs::remove_all(scratch);
  bool found = false;
  for (const GeneratedBlock& b : generated_blocks(text)) {
    if (b.name != GetParam()) continue;
    found = true;
    std::ostringstream report;
    const std::vector<StaleFigure> stale = stale_figures(std::string_view(text).substr(b.begin, b.end - b.begin), now);
    for (const StaleFigure& s : stale)
      report << kDocument << ":" << b.line + s.line << ": " << s.why << "\n  committed: " << s.committed << "\n  now:       " << s.generated
             << "\n";
    EXPECT_TRUE(stale.empty()) << "block " << GetParam() << " of " << kDocument
                               << " is stale; `bash scripts/validate.sh` rewrites it:\n"
                               << report.str();
  }
  EXPECT_TRUE(found) << kDocument << " has no block " << GetParam();
}

std::vector<std::string> block_names() {
  std::vector<std::string> names;
  for (const Block& b : blocks()) names.push_back(b.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Blocks, CommittedTable, ::testing::ValuesIn(block_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace validation
