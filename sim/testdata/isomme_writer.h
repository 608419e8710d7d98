#pragma once
// An ISO-MME (ISO/TS 13499) data set written, the layout isomme_reader.h reads:
//
//   DIR/<test>.mme              the test: "Name :value" lines
//   DIR/Channel/<test>.chn      the channel list: "Number of channels", "Name of channel 001 :CODE / text"
//   DIR/Channel/<test>.001 ...  one file per channel: its header, then one sample a line
//
// Samples are printed with 10 significant digits (as channels/*.csv, stored_precision.h). Every
// file goes through write_file_atomic.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sim {

struct IsoMmeChannelOut {
  std::string code;        // 16-character ISO/TS 13499 code
  std::string name;        // "Name of the channel": what it is, in words
  std::string lab_code;    // "Laboratory channel code": the seatsim channel name
  std::string unit;        // as ISO-MME files write it: "g", "N", "Nm"
  double first_time = 0.0;     // s
  double interval = 0.0;       // s
  std::vector<double> values;  // in `unit`
};

struct IsoMmeTestOut {
  std::string name;                                         // file stem: "<name>.mme"
  std::vector<std::pair<std::string, std::string>> fields;  // of the .mme, in order
  std::vector<IsoMmeChannelOut> channels;                   // at most kIsoMmeMaxChannels
};

// Throws std::invalid_argument for more than 999 channels or a name with a path separator,
// std::runtime_error when a file cannot be written.
void write_isomme_test(const std::filesystem::path& dir, const IsoMmeTestOut& test);

}  // namespace sim
