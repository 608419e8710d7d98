#pragma once
// The cells of one line of a CSV file, split by libcsv (Debian's libcsv-dev; docs/architecture.md
// says why a library and not our own tokenizer): RFC 4180 quoting ("Head, x [g]" is one cell,
// "" inside quotes is a quote), spaces and tabs around unquoted cells trimmed, the separator
// chosen by the caller. A line is one record: a quoted cell cannot span lines (the readers count
// lines for their messages, and no lab file we know breaks a header cell over lines).
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/error.h"

namespace sim {

class CsvCells {
 public:
  explicit CsvCells(char separator);
  ~CsvCells();
  CsvCells(const CsvCells&) = delete;
  CsvCells& operator=(const CsvCells&) = delete;

  // The cells of `line` (no line end). Throws sim::InputError at `where` (its column set to the
  // byte where the quoting went wrong) for a quote inside an unquoted cell, text after a closing
  // quote or a quoted cell not closed on the line.
  const std::vector<std::string>& split(std::string_view line, SourceLocation where);

  char separator() const { return separator_; }

 private:
  struct Parser;
  Parser* parser_;
  char separator_;
  std::vector<std::string> cells_;
};

// The separator of a file from its first line: ';' when one stands outside quotes, else ',' when
// one does, else tab. (';' first: files that use it write decimal commas, which are not
// separators.)
char detect_csv_separator(std::string_view first_line);

}  // namespace sim
