#pragma once
// The generated blocks of docs/validation.md: for each, its marker name and the function that
// writes it from the runs of the decks it names (DeckRuns runs each deck once). One file a block
// under tools/validation/tables/.
#include <string>
#include <string_view>
#include <vector>

#include "tools/validation/deck_runs.h"
#include "tools/validation/figure_text.h"

namespace validation {

struct Block {
  std::string name;  // <!-- generated:NAME begin --> in docs/validation.md
  FigureText (*generate)(DeckRuns& runs);
};

const std::vector<Block>& blocks();
// Throws std::runtime_error listing the names when there is no block `name`.
const Block& block(std::string_view name);

// The document the blocks live in, relative to the source tree.
inline constexpr std::string_view kDocument = "docs/validation.md";

}  // namespace validation
