// Tests tools/validation/generated_blocks.cpp (the marker comments of docs/validation.md) and that
// the document holds exactly the blocks tools/validation/blocks.cpp writes, each once.
#include "tools/validation/generated_blocks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include "tools/validation/blocks.h"

namespace validation {
namespace {

const char* kText =
    "# Doc\n"
    "prose 1,194 N\n"
    "<!-- generated:a begin: bash scripts/validate.sh writes this -->\n"
    "| old |\n"
    "<!-- generated:a end -->\n"
    "more prose\n"
    "<!-- generated:b begin -->\n"
    "<!-- generated:b end -->\n";

TEST(GeneratedBlocks, FindsEachBlockBetweenItsMarkers) {
  const std::vector<GeneratedBlock> blocks = generated_blocks(kText);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].name, "a");
  EXPECT_EQ(blocks[0].line, 3u);
  EXPECT_EQ(std::string(kText).substr(blocks[0].begin, blocks[0].end - blocks[0].begin), "| old |\n");
  EXPECT_EQ(blocks[1].name, "b");
  EXPECT_EQ(blocks[1].begin, blocks[1].end);
}

TEST(GeneratedBlocks, ReplacesOnlyTheContent) {
  const std::string out = replace_block(kText, "a", "| new |\n| row |\n");
  EXPECT_EQ(out,
            "# Doc\nprose 1,194 N\n<!-- generated:a begin: bash scripts/validate.sh writes this -->\n| new |\n| row |\n"
            "<!-- generated:a end -->\nmore prose\n<!-- generated:b begin -->\n<!-- generated:b end -->\n");
  EXPECT_EQ(replace_block(replace_block(out, "b", "x\n"), "b", ""), out);
  EXPECT_THROW(replace_block(kText, "c", ""), std::runtime_error);
}

TEST(GeneratedBlocks, UnbalancedMarkersAreErrors) {
  EXPECT_THROW(generated_blocks("<!-- generated:a begin -->\n"), std::runtime_error);
  EXPECT_THROW(generated_blocks("<!-- generated:a end -->\n"), std::runtime_error);
  EXPECT_THROW(generated_blocks("<!-- generated:a begin -->\n<!-- generated:b begin -->\n"), std::runtime_error);
  EXPECT_THROW(generated_blocks("<!-- generated:a begin -->\n<!-- generated:a end -->\n"
                                "<!-- generated:a begin -->\n<!-- generated:a end -->\n"),
               std::runtime_error);
}

// Every block the generator writes stands in docs/validation.md, and nothing else is marked as
// generated there: a table whose writer was removed would otherwise never be checked again.
TEST(GeneratedBlocks, TheDocumentHoldsExactlyTheGeneratedBlocks) {
  std::ifstream in(std::filesystem::path(SEATSIM_SOURCE_DIR) / kDocument);
  ASSERT_TRUE(in) << kDocument;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::set<std::string> in_document, written;
  for (const GeneratedBlock& b : generated_blocks(text)) in_document.insert(b.name);
  for (const Block& b : blocks()) written.insert(b.name);
  EXPECT_EQ(in_document, written);
}

}  // namespace
}  // namespace validation
