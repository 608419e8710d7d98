#include "sim/testdata/csv_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/input_file.h"
#include "sim/testdata/csv_cells.h"
#include "sim/testdata/data_unit.h"

namespace sim {

namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

bool parse_plain_number(std::string_view cell, double& out) {
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

// Numbers with the file's decimal mark. Automatic with ';' decides at the first number that has a
// mark and keeps it for the whole file, so a file cannot mix 1,5 and 1.5.
class NumberReader {
 public:
  NumberReader(DecimalMark mark, char separator)
      : mark_(mark == DecimalMark::automatic && separator != ';' ? DecimalMark::point : mark) {}

  bool parse(const std::string& cell, double& out) {
    const bool has_comma = cell.find(',') != std::string::npos, has_point = cell.find('.') != std::string::npos;
    if (mark_ == DecimalMark::automatic && has_comma != has_point) {
      const DecimalMark guess = has_comma ? DecimalMark::comma : DecimalMark::point;
      if (!parse_with(guess, cell, out)) return false;
      mark_ = guess;
      return true;
    }
    return parse_with(mark_, cell, out);
  }

  // For messages: what the cells are read with.
  std::string mark_name() const { return mark_ == DecimalMark::comma ? "decimal comma" : "decimal point"; }

 private:
  static bool parse_with(DecimalMark mark, const std::string& cell, double& out) {
    if (mark != DecimalMark::comma) return cell.find(',') == std::string::npos && parse_plain_number(cell, out);
    if (cell.find('.') != std::string::npos) return false;
    std::string dotted = cell;
    for (char& c : dotted)
      if (c == ',') c = '.';
    return parse_plain_number(dotted, out);
  }

  DecimalMark mark_;
};

struct Column {
  std::string name;
  DataUnit unit;
  bool unit_given = false;
};

// The unit a header cell ends with: "[unit]" always; "(unit)" only when the text is a known unit,
// so that "Belt (left)" stays a name.
std::optional<size_t> unit_start(const std::string& cell) {
  if (cell.size() < 2) return std::nullopt;
  if (cell.back() == ']') {
    const size_t open = cell.rfind('[');
    if (open != std::string::npos) return open;
  }
  if (cell.back() == ')') {
    const size_t open = cell.rfind('(');
    if (open == std::string::npos) return std::nullopt;
    try {
      (void)parse_data_unit(trim(std::string_view(cell).substr(open + 1, cell.size() - open - 2)));
      return open;
    } catch (const std::invalid_argument&) {
    }
  }
  return std::nullopt;
}

// A units row's cell: "ms", "[ms]" or "(ms)"; empty: no unit.
std::string strip_unit_brackets(const std::string& cell) {
  if (cell.size() >= 2 && ((cell.front() == '[' && cell.back() == ']') || (cell.front() == '(' && cell.back() == ')')))
    return trim(std::string_view(cell).substr(1, cell.size() - 2));
  return cell;
}

void set_unit(Column& c, const std::string& unit_text, bool is_time, const SourceLocation& where) {
  c.unit_given = !unit_text.empty();
  try {
    c.unit = parse_data_unit(c.unit_given ? unit_text : is_time ? "s" : "1");
  } catch (const std::invalid_argument& e) {
    throw InputError(where, c.name, e.what());
  }
  if (is_time && c.unit.si_unit != "s")
    throw InputError(where, c.name, "the first column must be time, but its unit is '" + unit_text + "'");
}

Column parse_header_cell(const std::string& cell, bool is_time, const SourceLocation& where) {
  Column c;
  const std::optional<size_t> open = unit_start(cell);
  c.name = open ? trim(std::string_view(cell).substr(0, *open)) : cell;
  if (c.name.empty()) throw InputError(where, "", "empty column name in header");
  set_unit(c, open ? trim(std::string_view(cell).substr(*open + 1, cell.size() - *open - 2)) : "", is_time, where);
  return c;
}

std::string format_number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// A time column without a unit, read as seconds, must come at a plausible rate: in ms it would
// come 1000 times too slowly, and the filters would later fail with a rate error that does not say why.
void require_plausible_unitless_time(const TestSignal& s, const Column& time, const SourceLocation& header) {
  const size_t n = s.time.size();
  if (time.unit_given || n < 2 || !(s.time.back() > s.time.front())) return;
  const double rate = static_cast<double>(n - 1) / (s.time.back() - s.time.front());
  if (rate >= kMinPlausibleSampleRate) return;
  throw InputError(header, time.name,
                   "the time column has no unit; read as seconds its " + std::to_string(n) + " samples come at " +
                       format_number("%.6g", rate) + " Hz, slower than any crash test is recorded (at least " +
                       format_number("%.0f", kMinPlausibleSampleRate) +
                       " Hz): give its unit, 'name [ms]' or 'name [s]' in the header or a units row");
}

// The rows of a file, once its header is known.
class CsvTable {
 public:
  CsvTable(std::string path, DecimalMark decimal) : path_(std::move(path)), decimal_(decimal) {}

  void add_line(const std::string& line, int line_no) {
    if (!cells_) {
      cells_.emplace(detect_csv_separator(line));
      numbers_.emplace(decimal_, cells_->separator());
    }
    const std::vector<std::string>& cells = cells_->split(line, {path_, line_no, 0});
    if (columns_.empty() && pending_header_.empty()) return start(cells, line_no);
    if (!pending_header_.empty()) {
      if (is_units_row(cells)) return finish_header(cells, line_no);
      finish_header({}, line_no);
    }
    add_row(cells, line_no);
  }

  TestData finish(int last_line) {
    if (!pending_header_.empty()) finish_header({}, last_line);
    if (columns_.empty()) throw InputError({path_, last_line, 0}, "", "no data");
    if (data_.signals.front().time.empty()) throw InputError({path_, last_line, 0}, "", "header but no rows");
    if (header_line_ > 0) require_plausible_unitless_time(data_.signals.front(), columns_.front(), {path_, header_line_, 1});
    data_.source = path_;
    return std::move(data_);
  }

 private:
  void start(const std::vector<std::string>& cells, int line_no) {
    if (cells.size() < 2) throw InputError({path_, line_no, 0}, "", "need a time column and at least one channel");
    bool numeric = true;
    double v = 0.0;
    for (const std::string& c : cells) numeric = numeric && numbers_->parse(c, v);
    if (!numeric) {
      pending_header_ = cells;
      header_line_ = line_no;
      return;
    }
    columns_.push_back({"time", {1.0, "s"}, true});  // a file without header: seconds, as documented
    for (size_t k = 1; k < cells.size(); ++k) columns_.push_back({"column_" + std::to_string(k), {1.0, "1"}, true});
    make_signals();
    add_row(cells, line_no);
  }

  // The line after a header without any unit is a units row when none of its cells is a number.
  bool is_units_row(const std::vector<std::string>& cells) {
    for (const std::string& h : pending_header_)
      if (unit_start(h)) return false;
    double v = 0.0;
    for (const std::string& c : cells)
      if (numbers_->parse(c, v)) return false;
    return true;
  }

  void finish_header(const std::vector<std::string>& units, int units_line) {
    if (!units.empty() && units.size() != pending_header_.size())
      throw InputError({path_, units_line, 0}, "", "the units row has " + std::to_string(units.size()) +
                                                       " cells, the header " + std::to_string(pending_header_.size()));
    for (size_t k = 0; k < pending_header_.size(); ++k) {
      columns_.push_back(parse_header_cell(pending_header_[k], k == 0, {path_, header_line_, 0}));
      if (!units.empty())
        set_unit(columns_.back(), strip_unit_brackets(units[k]), k == 0, {path_, units_line, static_cast<int>(k + 1)});
    }
    pending_header_.clear();
    make_signals();
  }

  void make_signals() {
    for (size_t k = 1; k < columns_.size(); ++k)
      data_.signals.push_back({columns_[k].name, "", columns_[k].unit.si_unit, path_, {}, {}, std::nullopt});
  }

  void add_row(const std::vector<std::string>& cells, int line_no) {
    if (cells.size() != columns_.size())
      throw InputError({path_, line_no, 0}, "", "expected " + std::to_string(columns_.size()) + " cells, found " +
                                                    std::to_string(cells.size()));
    double time = 0.0;
    for (size_t k = 0; k < cells.size(); ++k) {
      const SourceLocation where{path_, line_no, static_cast<int>(k + 1)};
      double v = 0.0;
      if (!numbers_->parse(cells[k], v)) {
        // The decimal mark is named where it could be the cause.
        const bool marked = cells[k].find_first_of(",.") != std::string::npos;
        throw InputError(where, columns_[k].name, "'" + cells[k] + "' is not a number" +
                                                      (marked ? " (read with a " + numbers_->mark_name() + ")" : ""));
      }
      v *= columns_[k].unit.factor;
      require_in_magnitude_limit(v, columns_[k].unit.si_unit, where, columns_[k].name);
      if (k == 0) {
        if (!data_.signals[0].time.empty() && v < data_.signals[0].time.back())
          throw InputError(where, columns_[0].name, "time decreases");
        time = v;
      } else {
        data_.signals[k - 1].time.push_back(time);
        data_.signals[k - 1].values.push_back(v);
      }
    }
  }

  std::string path_;
  DecimalMark decimal_;
  std::optional<CsvCells> cells_;
  std::optional<NumberReader> numbers_;
  std::vector<std::string> pending_header_;  // a header row waiting to see whether a units row follows
  int header_line_ = 0;                      // 0: no header
  std::vector<Column> columns_;
  TestData data_;
};

}  // namespace

TestData read_csv(const std::string& path, DecimalMark decimal) {
  check_input_file({path, path, kMaxTestDataBytes, nullptr, {path, 0, 0}, ""});  // no FIFO, no device
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "", "cannot open file");
  CsvTable table(path, decimal);
  std::string line;
  int line_no = 0;
  std::size_t next_offset = 0;  // byte offset of the next line in the file
  while (std::getline(in, line)) {
    ++line_no;
    require_utf8_line(line, path, line_no, next_offset);
    next_offset += line.size() + 1;
    if (line_no == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // BOM
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    table.add_line(t, line_no);
  }
  return table.finish(line_no);
}

}  // namespace sim
