#pragma once
// A Markdown table whose cells are FigureText, so that its figures keep their tolerances.
#include <vector>

#include "tools/validation/figure_text.h"

namespace validation {

class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<FigureText> header) : header_(std::move(header)) {}
  // Throws std::logic_error when the row has another number of cells than the header.
  MarkdownTable& row(std::vector<FigureText> cells);
  // "| h1 | h2 |\n|---|---|\n| c1 | c2 |\n..."
  FigureText text() const;

 private:
  std::vector<FigureText> header_;
  std::vector<std::vector<FigureText>> rows_;
};

}  // namespace validation
