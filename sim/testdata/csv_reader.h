#pragma once
// CSV time histories, as seatsim writes them (channels/<group>.csv) and as labs export them:
//
//   time [s], center.head.accel.x [m/s^2], belt.lap_left.force [lbf]
//   "Time [ms]";"Head, x [g]";"Belt (kN)"
//   0;0,1;12,5
//
// The first column is time. A header cell is "name [unit]" or "name (unit)" (parentheses only
// when what they hold is a unit); a header without units may be followed by a units row ("ms;g;kN"
// or "[ms];[g];[kN]"). A cell without a unit has unit "1"; a time column without one is seconds,
// unless its samples would then be implausibly slow, which is an error asking for the unit. A file
// whose first line is all numbers has no header: its columns are time (s) and "column_1",
// "column_2" ... (unit 1). Cells are split by libcsv (csv_cells.h): quoting per RFC 4180,
// separator ';' when the first line has one outside quotes, else ',', else tab. Decimal commas
// when asked (DecimalMark::comma) or, with ';', when the first decimal number has one. Lines
// starting with '#' and blank lines are skipped. Units go to SI with parse_data_unit ("g" =
// 9.80665 m/s²). docs/test-data.md 1 describes every case.
#include <string>

#include "sim/core/decimal_mark.h"
#include "sim/testdata/test_data.h"

namespace sim {

// A time column without a unit whose samples, read as seconds, come slower than this is refused:
// SAE J211's lowest class, CFC 60 (−3 dB at 100 Hz), already asks for about ten samples a period
// of its corner frequency, and a time column in ms read as seconds is 1000 times too slow.
inline constexpr double kMinPlausibleSampleRate = 1000.0;  // Hz

// Throws sim::InputError with file, line and column (the cell's number): a row with the wrong
// number of cells, a cell that is not a number, misplaced quotes, time that decreases, an unknown
// unit, a time column without a unit at an implausible rate, an empty file.
TestData read_csv(const std::string& path, DecimalMark decimal = DecimalMark::automatic);

}  // namespace sim
