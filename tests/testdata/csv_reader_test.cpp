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
