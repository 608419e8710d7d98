#include "sim/testdata/isomme_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/input_file.h"
#include "sim/testdata/data_unit.h"

namespace sim {

namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

bool parse_number(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(begin, t.data() + t.size(), out);
  return ec == std::errc() && ptr == t.data() + t.size() && std::isfinite(out);
}

// `path`, once sim/core/input_file.h allows it: a regular file (a FIFO would block the read
// forever, /dev/zero would never end it) of at most kMaxTestDataBytes.
const std::string& checked(const std::string& path) {
  check_input_file({path, path, kMaxTestDataBytes, nullptr, {path, 0, 0}, ""});
  return path;
}

// One ISO-MME file read line by line: knows the line number and the byte offset, and refuses a
// line that is not UTF-8 (or holds a NUL) before anything else looks at it.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(checked(path), std::ios::binary) {
    if (!in_) throw InputError({path, 0, 0}, "", "cannot open file");
  }

  // Reads one line without its CR, and drops a UTF-8 BOM on the first line.
  bool next(std::string& line) {
    line_start_ = next_offset_;
    if (!std::getline(in_, line)) return false;
    ++line_no_;
    require_utf8_line(line, path_, line_no_, line_start_);
    next_offset_ += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    return true;
  }

  int line_no() const { return line_no_; }
  // Byte offset of the start of the line last read (or of the end, after the last one).
  std::uintmax_t line_start() const { return line_start_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
  std::uintmax_t line_start_ = 0, next_offset_ = 0;
};

// A declared count -> size_t, or InputError (path:line, key) saying what was expected: a whole
// number from 0 to `most`.
std::size_t declared_count(const std::string& value, std::size_t most, const SourceLocation& where,
                           const std::string& key, const std::string& why_most) {
  double n = 0.0;
  if (!parse_number(value, n) || n < 0.0 || n != std::floor(n))
    throw InputError(where, key, "expected a whole number from 0 to " + std::to_string(most) + ", found '" + value + "'");
  if (n > static_cast<double>(most))
    throw InputError(where, key, "expected a whole number from 0 to " + std::to_string(most) + " (" + why_most +
                                     "), found " + value);
  return static_cast<std::size_t>(n);
}

// "Name   :value" -> (Name, value). False for a line without ':'.
bool split_field(const std::string& line, std::string& name, std::string& value) {
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return false;
  name = trim(std::string_view(line).substr(0, colon));
  value = trim(std::string_view(line).substr(colon + 1));
  return !name.empty();
}

const IsoMmeField& required(const IsoMmeHeader& h, const std::string& key, const std::string& path) {
  const auto it = h.find(key);
  if (it == h.end()) throw InputError({path, 0, 0}, key, "required field is missing");
  if (it->second.value == "NOVALUE") throw InputError({path, it->second.line, 0}, key, "required field is NOVALUE");
  return it->second;
}

double required_number(const IsoMmeHeader& h, const std::string& key, const std::string& path) {
  const IsoMmeField& f = required(h, key, path);
  double v = 0.0;
  if (!parse_number(f.value, v)) throw InputError({path, f.line, 0}, key, "'" + f.value + "' is not a number");
  return v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The file in `dir` whose name equals `name` ignoring case; empty when there is none.
std::string find_file_nocase(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  const std::string want = lower(name);
  std::vector<std::string> hits;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (lower(e.path().filename().string()) == want) hits.push_back(e.path().string());
  std::sort(hits.begin(), hits.end());  // deterministic when names differ only in case
  return hits.empty() ? std::string() : hits.front();
}

}  // namespace

IsoMmeHeader read_isomme_header(const std::string& path) {
  LineReader in(path);
  IsoMmeHeader h;
  std::string line, name, value;
  while (in.next(line)) {
    if (trim(line).empty()) continue;
    if (!split_field(line, name, value)) break;
    h.emplace(name, IsoMmeField{value, in.line_no()});  // the first occurrence wins
  }
  return h;
}

std::optional<int> isomme_code_cfc(const std::string& code) {
  if (code.size() != 16) return std::nullopt;
  switch (std::toupper(static_cast<unsigned char>(code[15]))) {
    case 'A': return 1000;
    case 'B': return 600;
    case 'C': return 180;
    case 'D': return 60;
    default: return std::nullopt;
  }
}

TestSignal read_isomme_channel(const std::string& path) {
  LineReader in(path);
  IsoMmeHeader h;
  std::string line, name, value;
  bool have_sample_line = false;
  while (in.next(line)) {
    if (trim(line).empty()) continue;
    if (!split_field(line, name, value)) {
      have_sample_line = true;
      break;
    }
    h.emplace(name, IsoMmeField{value, in.line_no()});
  }
  // Bytes from the first sample line to the end of the file: what the samples must fit in.
  std::error_code size_error;
  const std::uintmax_t file_size = fs::file_size(path, size_error);
  TestSignal s;
  s.source = path;
  s.name = required(h, "Channel code", path).value;
  if (const auto it = h.find("Name of the channel"); it != h.end() && it->second.value != "NOVALUE")
    s.description = it->second.value;
  const double dt = required_number(h, "Sampling interval", path);
  if (!(dt > 0.0))
    throw InputError({path, h.at("Sampling interval").line, 0}, "Sampling interval", "must be positive");
  const double t0 = required_number(h, "Time of first sample", path);
  // The declared count is checked before anything is allocated for it: against seatsim's limit,
  // and against the bytes left (a sample takes at least 2, a digit and a line end; the last
  // one may lack the line end).
  const IsoMmeField& count_field = required(h, "Number of samples", path);
  const SourceLocation count_where{path, count_field.line, 0};
  double count_d = 0.0;
  if (!parse_number(count_field.value, count_d) || count_d < 0.0 || count_d != std::floor(count_d))
    throw InputError(count_where, "Number of samples", "expected a whole number, found '" + count_field.value + "'");
  if (!size_error) {
    const std::uintmax_t left = have_sample_line ? file_size - std::min(file_size, in.line_start()) : 0;
    if (count_d > static_cast<double>((left + 1) / 2))
      throw InputError(count_where, "Number of samples",
                       "declares " + count_field.value + " samples, but only " + std::to_string(left) +
                           " bytes follow the header (a sample takes at least 2: a digit and a line end)");
  }
  if (count_d > static_cast<double>(kMaxTestDataSamples))
    throw InputError(count_where, "Number of samples",
                     "expected at most " + std::to_string(kMaxTestDataSamples) +
                         " samples (seatsim's limit for one channel), found " + count_field.value);
  const size_t count = static_cast<size_t>(count_d);
  DataUnit unit;
  const IsoMmeField& unit_field = required(h, "Unit", path);
  try {
    unit = parse_data_unit(unit_field.value);
  } catch (const std::invalid_argument& e) {
    throw InputError({path, unit_field.line, 0}, "Unit", e.what());
  }
  s.unit = unit.si_unit;
  if (const auto it = h.find("Channel frequency class"); it != h.end()) {
    double c = 0.0;
    if (parse_number(it->second.value, c)) s.recorded_cfc = static_cast<int>(std::lround(c));
  }
  if (!s.recorded_cfc) s.recorded_cfc = isomme_code_cfc(s.name);

  s.values.reserve(count);
  bool pending = have_sample_line;
  while (s.values.size() < count) {
    if (!pending && !in.next(line))
      throw InputError({path, in.line_no(), 0}, "", "truncated: " + std::to_string(s.values.size()) + " of " +
                                                        std::to_string(count) + " samples");
    pending = false;
    if (trim(line).empty()) continue;
    double v = 0.0;
    const std::string key = "sample " + std::to_string(s.values.size() + 1);
    if (!parse_number(line, v)) throw InputError({path, in.line_no(), 0}, key, "'" + trim(line) + "' is not a number");
    require_in_magnitude_limit(v * unit.factor, unit.si_unit, {path, in.line_no(), 0}, key);
    s.values.push_back(v * unit.factor);
  }
  while (in.next(line))
    if (!trim(line).empty())
      throw InputError({path, in.line_no(), 0}, "", "more samples than 'Number of samples' (" + std::to_string(count) + ")");
  s.time.resize(count);
  for (size_t k = 0; k < count; ++k) s.time[k] = t0 + static_cast<double>(k) * dt;
  return s;
}

IsoMmeChannelList read_isomme_channel_list(const std::string& path) {
  LineReader in(path);
  IsoMmeChannelList list;
  std::string line, name, value;
  const std::string prefix = "Name of channel ";
  const std::string why = "ISO-MME channel files are numbered .001 to .999";
  while (in.next(line)) {
    if (trim(line).empty()) continue;
    const SourceLocation where{path, in.line_no(), 0};
    if (!split_field(line, name, value)) throw InputError(where, "", "expected 'Name :value'");
    if (name == "Number of channels") {
      list.declared_count = static_cast<int>(declared_count(value, kIsoMmeMaxChannels, where, name, why));
    } else if (name.rfind(prefix, 0) == 0) {
      const std::string number_text = name.substr(prefix.size());
      const size_t number = declared_count(number_text, kIsoMmeMaxChannels, where, name, why);
      if (number < 1) throw InputError(where, name, "expected a channel number from 1 to 999, found '" + number_text + "'");
      const std::string code = trim(value.substr(0, value.find('/')));  // "CODE / description"
      list.codes[static_cast<int>(number)] = code;
    }
  }
  if (list.codes.empty()) throw InputError({path, in.line_no(), 0}, "", "no 'Name of channel' lines");
  return list;
}

TestData read_isomme_test(const std::string& path) {
  const fs::path p(path);
  fs::path chn;
  std::string stem = p.stem().string();
  if (lower(p.extension().string()) == ".chn") {
    chn = p;
  } else {
    read_isomme_header(path);  // the .mme must at least open
    // The channel folder is "Channel" in ISO/TS 13499; some exports write "CHANNEL" or "channel".
    const std::string folder = find_file_nocase(p.parent_path().empty() ? fs::path(".") : p.parent_path(), "Channel");
    const std::string found = folder.empty() ? std::string() : find_file_nocase(folder, stem + ".chn");
    if (found.empty()) throw InputError({path, 0, 0}, "", "no channel list Channel/" + stem + ".chn beside the test file");
    chn = found;
  }
  TestData data;
  data.source = path;
  const IsoMmeChannelList list = read_isomme_channel_list(chn.string());
  if (list.declared_count != 0 && list.declared_count != static_cast<int>(list.codes.size()))
    data.notes.push_back(chn.string() + ": declares " + std::to_string(list.declared_count) + " channels, lists " +
                         std::to_string(list.codes.size()));
  size_t missing = 0;
  for (const auto& [number, code] : list.codes) {
    char ext[8];
    std::snprintf(ext, sizeof ext, ".%03d", number);
    const std::string file = find_file_nocase(chn.parent_path(), chn.stem().string() + ext);
    if (file.empty()) {
      ++missing;
      continue;
    }
    TestSignal s = read_isomme_channel(file);
    if (s.name != code)
      data.notes.push_back(file + ": the channel list names channel " + std::to_string(number) + " '" + code +
                           "', the file says '" + s.name + "'; the file's code is used");
    data.signals.push_back(std::move(s));
  }
  if (missing > 0)
    data.notes.push_back(std::to_string(missing) + " of " + std::to_string(list.codes.size()) +
                         " listed channel files are missing");
  return data;
}

}  // namespace sim
