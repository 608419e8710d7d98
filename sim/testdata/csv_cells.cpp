#include "sim/testdata/csv_cells.h"

#include <csv.h>

namespace sim {

struct CsvCells::Parser {
  csv_parser p;
};

namespace {

void on_cell(void* text, size_t length, void* cells) {
  static_cast<std::vector<std::string>*>(cells)->emplace_back(text ? static_cast<const char*>(text) : "", length);
}

void on_record_end(int, void*) {}

}  // namespace

CsvCells::CsvCells(char separator) : parser_(new Parser), separator_(separator) {
  // Strict: a stray quote is an error, not a character; STRICT_FINI: an unclosed quote at the end of the
  // line is one too. Without CSV_REPALL_NL the line end is ours (split gets lines without it).
  if (csv_init(&parser_->p, CSV_STRICT | CSV_STRICT_FINI) != 0) {
    delete parser_;
    throw std::bad_alloc();
  }
  csv_set_delim(&parser_->p, static_cast<unsigned char>(separator));
}

CsvCells::~CsvCells() {
  csv_free(&parser_->p);
  delete parser_;
}

const std::vector<std::string>& CsvCells::split(std::string_view line, SourceLocation where) {
  cells_.clear();
  const size_t read = csv_parse(&parser_->p, line.data(), line.size(), on_cell, on_record_end, &cells_);
  const bool malformed = read != line.size();
  // csv_fini ends the record (its last cell) and leaves the parser ready for the next line.
  const bool unclosed = csv_fini(&parser_->p, on_cell, on_record_end, &cells_) != 0;
  if (malformed || unclosed) {
    // libcsv keeps its error state; a fresh parser lets this object go on (a caller may catch and read on).
    csv_free(&parser_->p);
    csv_init(&parser_->p, CSV_STRICT | CSV_STRICT_FINI);
    csv_set_delim(&parser_->p, static_cast<unsigned char>(separator_));
    where.column = static_cast<int>(malformed ? read + 1 : line.size());
    throw InputError(where, "", malformed ? "misplaced quote: a '\"' inside an unquoted cell or text after a closing quote"
                                          : "a quoted cell is not closed on its line (a cell cannot span lines)");
  }
  return cells_;
}

char detect_csv_separator(std::string_view first_line) {
  bool quoted = false, comma = false, tab = false;
  for (const char c : first_line) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    if (c == ';') return ';';
    comma = comma || c == ',';
    tab = tab || c == '\t';
  }
  return comma ? ',' : tab ? '\t' : ',';
}

}  // namespace sim
