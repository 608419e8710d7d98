#include "sim/testdata/test_data.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/input_file.h"
#include "sim/core/utf8.h"
#include "sim/testdata/csv_reader.h"
#include "sim/testdata/isomme_reader.h"

namespace sim {

const TestSignal* TestData::find(std::string_view name) const {
  for (const TestSignal& s : signals)
    if (s.name == name) return &s;
  return nullptr;
}

void require_utf8_line(std::string_view line, const std::string& path, int line_no, std::size_t line_offset) {
  const std::optional<std::size_t> bad = first_invalid_utf8(line);
  if (!bad) return;
  const auto byte = static_cast<unsigned char>(line[*bad]);
  const std::string offset = "byte offset " + std::to_string(line_offset + *bad) + " of the file";
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", byte);
  throw InputError({path, line_no, static_cast<int>(*bad + 1)}, "",
                   byte == 0 ? "NUL byte at " + offset : "invalid UTF-8: byte " + std::string(hex) + " at " + offset);
}

void require_in_magnitude_limit(double value, const std::string& si_unit, const SourceLocation& where,
                                const std::string& key) {
  if (std::abs(value) <= kMaxTestDataMagnitude) return;
  char text[96];
  std::snprintf(text, sizeof text, "%g%s%s is beyond the magnitude limit %g for test data", value,
                si_unit == "1" ? "" : " ", si_unit == "1" ? "" : si_unit.c_str(), kMaxTestDataMagnitude);
  throw InputError(where, key, text);
}

namespace {

// The one .mme (any case) in an ISO-MME test folder; an error lists what is there otherwise.
std::string test_file_in_folder(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".mme" && entry.is_regular_file()) found.push_back(entry.path().string());
  }
  if (ec) throw InputError({folder, 0, 0}, "", "cannot list the folder: " + ec.message());
  std::sort(found.begin(), found.end());
  if (found.size() == 1) return found.front();
  if (found.empty()) throw InputError({folder, 0, 0}, "", "a folder given as test data must hold an ISO-MME test (<test>.mme with Channel/), found no .mme");
  std::string names;
  for (const std::string& f : found) names += (names.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
  throw InputError({folder, 0, 0}, "", "holds " + std::to_string(found.size()) + " ISO-MME tests (" + names + "); name the .mme");
}

}  // namespace

TestData read_test_data(const std::string& path, DecimalMark decimal) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return read_test_data(test_file_in_folder(path), decimal);
  check_input_file({path, path, kMaxTestDataBytes, nullptr, {path, 0, 0}, ""});  // no FIFO, no device, no folder
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".csv" || ext == ".txt") return read_csv(path, decimal);
  if (ext == ".mme" || ext == ".chn") return read_isomme_test(path);
  if (ext.size() == 4 && std::all_of(ext.begin() + 1, ext.end(), [](unsigned char c) { return std::isdigit(c); })) {
    TestData d;
    d.source = path;
    d.signals.push_back(read_isomme_channel(path));
    return d;
  }
  throw InputError({path, 0, 0}, "", "unknown test data format '" + ext +
                                          "' (expected .csv, .txt, .mme, .chn or an ISO-MME channel file .001 ...)");
}

}  // namespace sim
