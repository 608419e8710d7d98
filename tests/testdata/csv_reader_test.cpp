// Tests sim/testdata/csv_reader.cpp and overlay.cpp.
#include "sim/testdata/csv_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/core/error.h"
#include "sim/core/units.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/overlay.h"

namespace sim {
namespace {

const std::string kDir = std::string(SEATSIM_TEST_DATA_DIR) + "/testdata/";

class ScratchFile {
 public:
  ScratchFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() / ("seatsim_csv_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  ~ScratchFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(CsvReader, HeaderUnitsGoToSi) {
  const ScratchFile f("units.csv", "time [ms], head.x [g], belt [lbf], neck [N*m]\n0, 1, 100, 2\n1, 2, 200, 3\n");
  const TestData d = read_csv(f.path());
  ASSERT_EQ(d.signals.size(), 3u);
  EXPECT_EQ(d.signals[0].name, "head.x");
  EXPECT_EQ(d.signals[0].unit, "m/s^2");
  EXPECT_DOUBLE_EQ(d.signals[0].values[1], 2.0 * kStandardGravity);
  EXPECT_DOUBLE_EQ(d.signals[0].time[1], 1e-3);
  EXPECT_EQ(d.signals[1].unit, "N");
  EXPECT_DOUBLE_EQ(d.signals[1].values[0], 100.0 * kPoundForce);
  EXPECT_EQ(d.signals[2].unit, "N*m");
}

TEST(CsvReader, HeaderlessTwoColumnFile) {
  const TestData d = read_csv(kDir + "iso18571_reference.csv");
  ASSERT_EQ(d.signals.size(), 1u);
  EXPECT_EQ(d.signals[0].name, "column_1");
  ASSERT_EQ(d.signals[0].values.size(), 600u);
  EXPECT_NEAR(d.signals[0].time.back(), 0.0599, 1e-12);
  EXPECT_DOUBLE_EQ(d.signals[0].values[0], -0.050519208141545147);
  EXPECT_NEAR(uniform_sample_interval(d.signals[0].time), 1e-4, 1e-12);
}

TEST(CsvReader, ErrorsNameFileLineAndColumn) {
  auto error_of = [](const std::string& text) {
    const ScratchFile f("bad.csv", text);
    try {
      read_csv(f.path());
    } catch (const InputError& e) {
      return std::string(e.what()).substr(f.path().size());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("time [s], a [N]\n0, 1\n0.1\n"), ":3: expected 2 cells, found 1");
  EXPECT_EQ(error_of("time [s], a [N]\n0, 1\n0.1, x\n"), ":3:2: a: 'x' is not a number");
  EXPECT_EQ(error_of("time [s], a [N]\n0.2, 1\n0.1, 1\n"), ":3:1: time: time decreases");
  EXPECT_EQ(error_of("time [s], a [parsec]\n0, 1\n"), ":1: a: unknown unit 'parsec'");
  EXPECT_EQ(error_of("time [N], a [N]\n0, 1\n"), ":1: time: the first column must be time, but its unit is 'N'");
  EXPECT_EQ(error_of(""), ": no data");  // no line to point at
}

std::string csv_error(const std::string& text) {
  const ScratchFile f("bad.csv", text);
  try {
    read_csv(f.path());
  } catch (const InputError& e) {
    return std::string(e.what()).substr(f.path().size());
  }
  return "no error";
}

// Text that is not UTF-8 (or holds a NUL) stopped nowhere and later broke the JSON output of
// seatsim criteria and correlate (nlohmann type_error 316). It is an input error that names the
// line, the column and the byte offset in the file.
TEST(CsvReader, InvalidUtf8AndNulAreErrorsWithByteOffset) {
  EXPECT_EQ(csv_error("time [s], a\xFF\xFE\xFD [N]\n0, 1\n"),
            ":1:12: invalid UTF-8: byte 0xFF at byte offset 11 of the file");
  EXPECT_EQ(csv_error("time [s], a [N]\n0, 1\n# caf\xC3\n0.1, 2\n"),
            ":3:6: invalid UTF-8: byte 0xC3 at byte offset 26 of the file");
  EXPECT_EQ(csv_error(std::string("time [s], a [N]\n0, 1\0\n", 22)), ":2:5: NUL byte at byte offset 20 of the file");
  // A byte-order mark and well-formed multibyte names stay fine.
  const ScratchFile ok("ok.csv", "\xEF\xBB\xBFtime [s], \xC3\xA9lan [N]\n0, 1\n0.1, 2\n");
  EXPECT_EQ(read_csv(ok.path()).signals[0].name, "\xC3\xA9lan");
}

// Values near DBL_MAX overflowed the rating and the filters (seatsim correlate: SIGSEGV). No
// measured quantity comes near ±1e100 in SI, so a larger value is an input error that points.
TEST(CsvReader, ValuesBeyondTheMagnitudeLimitAreErrors) {
  EXPECT_EQ(csv_error("time [s], a [N]\n0, 1\n0.1, 1e308\n"),
            ":3:2: a: 1e+308 N is beyond the magnitude limit 1e+100 for test data");
  EXPECT_EQ(csv_error("time [s], a [kN]\n0, -1e98\n"), ":2:2: a: -1e+101 N is beyond the magnitude limit 1e+100 for test data");
  EXPECT_EQ(csv_error("time [s], a [N]\n1e200, 1\n"), ":2:1: time: 1e+200 s is beyond the magnitude limit 1e+100 for test data");
  EXPECT_EQ(csv_error("time [s], a [N]\n0, 1e99\n0.1, 2\n"), "no error");
}

// The dialects of lab exports, each the same three samples at 10 kHz: head 1.5, 2.25, -0.5 g;
// belt 2, 3, 4.5 kN.
const char* const kPlainDialect = "time [s], Head x [g], Belt [kN]\n0, 1.5, 2\n0.0001, 2.25, 3\n0.0002, -0.5, 4.5\n";

void expect_same_numbers(const TestData& d, const std::string& head_name) {
  const TestData ref = [] {
    const ScratchFile f("plain.csv", kPlainDialect);
    return read_csv(f.path());
  }();
  ASSERT_EQ(d.signals.size(), 2u);
  EXPECT_EQ(d.signals[0].name, head_name);
  EXPECT_EQ(d.signals[1].name, "Belt");
  for (size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(d.signals[c].unit, ref.signals[c].unit);
    ASSERT_EQ(d.signals[c].values.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(d.signals[c].values[k], ref.signals[c].values[k]) << c << " " << k;
      EXPECT_NEAR(d.signals[c].time[k], ref.signals[c].time[k], 1e-18) << c << " " << k;  // 0.1e-3 vs 0.0001
    }
  }
  EXPECT_DOUBLE_EQ(d.signals[0].values[1], 2.25 * kStandardGravity);
  EXPECT_DOUBLE_EQ(d.signals[1].values[2], 4500.0);
}

TEST(CsvReader, QuotedHeaderWithACommaIsOneCell) {
  const ScratchFile f("quoted.csv", "\"Time [s]\",\"Head, x [g]\",\"Belt [kN]\"\r\n\"0\",1.5,2\r\n0.0001,\"2.25\",3\r\n"
                                    "0.0002,-0.5,4.5\r\n");
  expect_same_numbers(read_csv(f.path()), "Head, x");
}

TEST(CsvReader, SemicolonsWithDecimalCommasAreDetected) {
  const ScratchFile f("semicolon.csv", "Time [s];Head, x [g];Belt [kN]\n0;1,5;2\n0,0001;2,25;3\n0,0002;-0,5;4,5\n");
  expect_same_numbers(read_csv(f.path()), "Head, x");
  // Asked for: the same; with ',' separators the cells are quoted.
  expect_same_numbers(read_csv(f.path(), DecimalMark::comma), "Head, x");
  const ScratchFile q("quoted_comma.csv", "\"Time [s]\",\"Head x [g]\",Belt [kN]\n0,\"1,5\",2\n\"0,0001\",\"2,25\",3\n"
                                          "\"0,0002\",\"-0,5\",\"4,5\"\n");
  expect_same_numbers(read_csv(q.path(), DecimalMark::comma), "Head x");
  // Semicolons with decimal points stay points.
  const ScratchFile p("semicolon_point.csv", "Time [s];Head x [g];Belt [kN]\n0;1.5;2\n0.0001;2.25;3\n0.0002;-0.5;4.5\n");
  expect_same_numbers(read_csv(p.path()), "Head x");
}

TEST(CsvReader, TimeInMillisecondsFromTheHeaderOrAUnitsRow) {
  const ScratchFile ms("ms.csv", "Time [ms];Head x [g];Belt [kN]\n0;1,5;2\n0,1;2,25;3\n0,2;-0,5;4,5\n");
  expect_same_numbers(read_csv(ms.path()), "Head x");
  const ScratchFile row("units_row.csv", "Time,Head x,Belt\nms,g,kN\n0,1.5,2\n0.1,2.25,3\n0.2,-0.5,4.5\n");
  expect_same_numbers(read_csv(row.path()), "Head x");
  const ScratchFile bracketed("units_row_brackets.csv", "Time;Head x;Belt\n[ms];[g];[kN]\n0;1,5;2\n0,1;2,25;3\n0,2;-0,5;4,5\n");
  expect_same_numbers(read_csv(bracketed.path()), "Head x");
  const ScratchFile parens("parens.csv", "Time (ms),Head x (g),Belt (kN)\n0,1.5,2\n0.1,2.25,3\n0.2,-0.5,4.5\n");
  expect_same_numbers(read_csv(parens.path()), "Head x");
  // Parentheses that hold no unit are part of the name.
  const ScratchFile name("paren_name.csv", "time [s], Belt (left) [N]\n0, 1\n0.0001, 2\n");
  EXPECT_EQ(read_csv(name.path()).signals[0].name, "Belt (left)");
}

// A time column in ms without a unit was read as seconds and failed later with "CFC 1000 needs a
// sample rate above 8479.59 Hz, got 10 Hz". It asks for the unit, naming the column.
TEST(CsvReader, TimeWithoutAUnitAtAnImplausibleRateAsksForTheUnit) {
  EXPECT_EQ(csv_error("Time;Head x [g]\n0;1\n0,1;2\n0,2;3\n"),
            ":1:1: Time: the time column has no unit; read as seconds its 3 samples come at 10 Hz, slower than any "
            "crash test is recorded (at least 1000 Hz): give its unit, 'name [ms]' or 'name [s]' in the header or a units row");
  // Seconds at 10 kHz without a unit are read as before.
  const ScratchFile s("seconds.csv", "Time, Head x [g]\n0, 1\n0.0001, 2\n");
  EXPECT_DOUBLE_EQ(read_csv(s.path()).signals[0].time[1], 1e-4);
}

TEST(CsvReader, DialectErrorsPoint) {
  EXPECT_EQ(csv_error("time [s], a [N]\n0, 1\"2\n"), ":2:5: misplaced quote: a '\"' inside an unquoted cell or text after a closing quote");
  EXPECT_EQ(csv_error("time [s], \"a [N]\n0, 1\n"), ":1:16: a quoted cell is not closed on its line (a cell cannot span lines)");
  // A file that has decided on its decimal comma does not read 1.5 too.
  EXPECT_EQ(csv_error("time [s];a [N]\n0;1,5\n0,0001;1.5\n"), ":3:2: a: '1.5' is not a number (read with a decimal comma)");
  EXPECT_EQ(csv_error("time [s],a [N]\n0,1\n0.0001,1,5\n"), ":3: expected 2 cells, found 3");
  EXPECT_EQ(csv_error("Time;a\nms;N;g\n0;1\n"), ":2: the units row has 3 cells, the header 2");
  EXPECT_EQ(csv_error("Time;a\nms;parsec\n0;1\n"), ":2:2: a: unknown unit 'parsec'");
}

TEST(CsvReader, IrregularRealDataIsReadButCannotBeFiltered) {
  // mcycle: row, time in ms, head acceleration in g; times repeat (several readings per time).
  const TestData d = read_csv(kDir + "mcycle.csv");
  ASSERT_EQ(d.signals.size(), 2u);
  std::vector<double> t_ms = d.signals[0].values, accel = d.signals[1].values;
  for (double& t : t_ms) t *= 1e-3;
  EXPECT_THROW(uniform_sample_interval(t_ms), std::invalid_argument);
  // Resampling handles repeated times as jumps; onto a uniform 1 kHz grid it can then be filtered.
  const std::vector<double> grid = uniform_grid(t_ms.front(), t_ms.back(), 1e-3);
  const std::vector<double> on_grid = resample_linear(t_ms, accel, grid);
  EXPECT_EQ(grid.size(), 56u);  // 2.4 ... 57.4 ms
  EXPECT_NO_THROW(cfc_filter(on_grid, 1e-3, Cfc::k60));
}

TEST(Overlay, FiltersAtNativeRateThenResamples) {
  TestSignal s{"x", "", "N", "mem", {}, {}, std::nullopt};
  for (int k = 0; k <= 1000; ++k) {
    s.time.push_back(k * 1e-4);
    s.values.push_back(k < 500 ? 0.0 : k == 500 ? 50.0 : 100.0);  // a step at 50 ms, odd about its midpoint
  }
  const std::vector<double> grid = uniform_grid(-0.01, 0.2, 1e-3);
  const TestOverlay o = make_overlay(s, "sim.x", grid, Cfc::k60);
  EXPECT_EQ(o.time.size(), 101u);  // only grid times inside the record: 0 ... 100 ms
  EXPECT_DOUBLE_EQ(o.time.front(), grid[10]);
  // The record minus 50 is odd about 50 ms, and so are the zero-phase filter and its reflected
  // padding: the filtered step passes through 50 there, to round-off.
  EXPECT_NEAR(o.values[50], 50.0, 1e-9);
  EXPECT_LT(o.values[45], 10.0);  // and it is smoothed, not shifted
  EXPECT_GT(o.values[55], 90.0);
  EXPECT_EQ(o.sim_channel, "sim.x");
  // Already recorded at CFC 60: not filtered again.
  s.recorded_cfc = 60;
  EXPECT_DOUBLE_EQ(make_overlay(s, "sim.x", grid, Cfc::k180).values[49], 0.0);
}

}  // namespace
}  // namespace sim
