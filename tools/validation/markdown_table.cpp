#include "tools/validation/markdown_table.h"

#include <stdexcept>

namespace validation {

namespace {

void line(FigureText& out, const std::vector<FigureText>& cells) {
  out.text("|");
  for (const FigureText& c : cells) out.text(" ").append(c).text(" |");
  out.text("\n");
}

}  // namespace

MarkdownTable& MarkdownTable::row(std::vector<FigureText> cells) {
  if (cells.size() != header_.size())
    throw std::logic_error("a table row of " + std::to_string(cells.size()) + " cells under " +
                           std::to_string(header_.size()) + " columns");
  rows_.push_back(std::move(cells));
  return *this;
}

FigureText MarkdownTable::text() const {
  FigureText out;
  line(out, header_);
  out.text("|");
  for (size_t i = 0; i < header_.size(); ++i) out.text("---|");
  out.text("\n");
  for (const std::vector<FigureText>& r : rows_) line(out, r);
  return out;
}

}  // namespace validation
