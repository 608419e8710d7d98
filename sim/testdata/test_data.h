#pragma once
// Measured time histories read from a test: CSV files and ISO-MME (ISO/TS 13499) data sets.
// Every value is SI once read (units.h); times are seconds.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/decimal_mark.h"
#include "sim/core/error.h"

namespace sim {

// The largest magnitude a sample may have once in SI. No measured quantity comes near it, and it
// keeps every later computation finite: the highest power any criterion raises a value to is
// HIC's 2.5, and n·(1e100)^2.5 stays far below DBL_MAX ≈ 1.8e308.
inline constexpr double kMaxTestDataMagnitude = 1e100;

// Most samples one channel (or CSV column) may declare: 20 million, 320 MB of time and values.
inline constexpr std::size_t kMaxTestDataSamples = 20'000'000;

struct TestSignal {
  std::string name;         // ISO-MME channel code ("11HEAD0000H3ACXA") or CSV column name
  std::string description;  // ISO-MME "Name of the channel"; empty for CSV
  std::string unit;         // SI unit of values ("m/s^2", "N", "N*m", "1", ...)
  std::string source;       // file the samples came from
  std::vector<double> time;    // s, non-decreasing
  std::vector<double> values;  // SI
  std::optional<int> recorded_cfc;  // J211 class the data already carries, if the file says so
};

struct TestData {
  std::string source;                 // the file opened
  std::vector<TestSignal> signals;
  std::vector<std::string> notes;     // what the reader noticed and worked round (missing channel files, ...)

  // nullptr when there is no signal of that name.
  const TestSignal* find(std::string_view name) const;
};

// Throws sim::InputError (path:line:column) when `line` holds an ill-formed UTF-8 sequence or a
// NUL byte: "invalid UTF-8: byte 0xFF at byte offset 123 of the file" (offset 0-based, counted
// from the start of the file; `line_offset` is where the line starts in it).
void require_utf8_line(std::string_view line, const std::string& path, int line_no, std::size_t line_offset);

// Throws sim::InputError (path:line:column, key) when |value| (SI) exceeds kMaxTestDataMagnitude.
void require_in_magnitude_limit(double value, const std::string& si_unit, const SourceLocation& where,
                                const std::string& key);

// Reads a CSV (.csv, .txt), an ISO-MME test (.mme), channel list (.chn) or one channel file
// (.001 ...), chosen by extension (case-insensitive), or an ISO-MME test folder (the one .mme in
// it, with its Channel/); `decimal` is a CSV's decimal mark (ISO-MME
// files use '.'). Throws sim::InputError with file and line.
TestData read_test_data(const std::string& path, DecimalMark decimal = DecimalMark::automatic);

}  // namespace sim
