#include "sim/testdata/csv_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/input_file.h"
#include "sim/testdata/data_unit.h"

namespace sim {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '"')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '"' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}

// Cells between separators, trimmed; a trailing separator ends in an empty cell. (As getline on
// a stringstream split them, without the stream: a third of the time of a long file's read.)
std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (start < line.size()) {
    size_t end = line.find(sep, start);
    if (end == std::string::npos) end = line.size();
    cells.push_back(trim(line.substr(start, end - start)));
    start = end + 1;
  }
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

bool parse_number(const std::string& cell, double& out) {
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

struct Column {
  std::string name;
  DataUnit unit;
};

// "name [unit]" -> name and unit.
Column parse_header_cell(const std::string& cell, bool is_time, const SourceLocation& where) {
  Column c;
  const size_t open = cell.rfind('[');
  std::string unit_text;
  if (open != std::string::npos && cell.back() == ']') {
    c.name = trim(cell.substr(0, open));
    unit_text = cell.substr(open + 1, cell.size() - open - 2);
  } else {
    c.name = cell;
    unit_text = is_time ? "s" : "1";
  }
  if (c.name.empty()) throw InputError(where, "", "empty column name in header");
  try {
    c.unit = parse_data_unit(unit_text);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, c.name, e.what());
  }
  if (is_time && c.unit.si_unit != "s")
    throw InputError(where, c.name, "the first column must be time, but its unit is '" + unit_text + "'");
  return c;
}

}  // namespace

TestData read_csv(const std::string& path) {
  check_input_file({path, path, kMaxTestDataBytes, nullptr, {path, 0, 0}, ""});  // no FIFO, no device
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "", "cannot open file");
  TestData data;
  data.source = path;
  std::vector<Column> columns;
  char sep = ',';
  std::string line;
  int line_no = 0;
  std::size_t next_offset = 0;  // byte offset of the next line in the file
  bool header_done = false;
  while (std::getline(in, line)) {
    ++line_no;
    require_utf8_line(line, path, line_no, next_offset);
    next_offset += line.size() + 1;
    if (line_no == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // BOM
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!header_done) {
      if (line.find(',') == std::string::npos) sep = line.find(';') != std::string::npos ? ';' : '\t';
      const std::vector<std::string> cells = split(t, sep);
      bool numeric = true;
      double dummy = 0.0;
      for (const std::string& c : cells) numeric = numeric && parse_number(c, dummy);
      if (numeric) {
        columns.push_back({"time", {1.0, "s"}});
        for (size_t k = 1; k < cells.size(); ++k) columns.push_back({"column_" + std::to_string(k), {1.0, "1"}});
      } else {
        for (size_t k = 0; k < cells.size(); ++k)
          columns.push_back(parse_header_cell(cells[k], k == 0, {path, line_no, 0}));
      }
      if (columns.size() < 2) throw InputError({path, line_no, 0}, "", "need a time column and at least one channel");
      for (size_t k = 1; k < columns.size(); ++k)
        data.signals.push_back({columns[k].name, "", columns[k].unit.si_unit, path, {}, {}, std::nullopt});
      header_done = true;
      if (!numeric) continue;
    }
    const std::vector<std::string> cells = split(t, sep);
    if (cells.size() != columns.size())
      throw InputError({path, line_no, 0}, "", "expected " + std::to_string(columns.size()) + " cells, found " +
                                                   std::to_string(cells.size()));
    double time = 0.0;
    for (size_t k = 0; k < cells.size(); ++k) {
      double v = 0.0;
      if (!parse_number(cells[k], v))
        throw InputError({path, line_no, static_cast<int>(k + 1)}, columns[k].name,
                         "'" + cells[k] + "' is not a number");
      v *= columns[k].unit.factor;
      require_in_magnitude_limit(v, columns[k].unit.si_unit, {path, line_no, static_cast<int>(k + 1)}, columns[k].name);
      if (k == 0) {
        if (!data.signals[0].time.empty() && v < data.signals[0].time.back())
          throw InputError({path, line_no, 1}, columns[0].name, "time decreases");
        time = v;
      } else {
        data.signals[k - 1].time.push_back(time);
        data.signals[k - 1].values.push_back(v);
      }
    }
  }
  if (!header_done) throw InputError({path, line_no, 0}, "", "no data");
  if (data.signals.front().time.empty()) throw InputError({path, line_no, 0}, "", "header but no rows");
  return data;
}

}  // namespace sim
