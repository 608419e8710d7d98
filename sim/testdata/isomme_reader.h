#pragma once
// ISO-MME (ISO/TS 13499) data sets, ASCII layout:
//
//   <test>.mme              test file: "Name of field :value" lines (laboratory, test number, ...)
//   Channel/<test>.chn      channel list: "Number of channels :79", "Name of channel 001 :CODE[ / text]"
//   Channel/<test>.001 ...  one file per channel: header lines "Name :value", then one sample a line
//
// A channel file's header gives "Channel code", "Unit", "Sampling interval" (s), "Time of first
// sample" (s), "Number of samples", "Channel frequency class" (a number or NOVALUE); any field may
// be NOVALUE. Time is rebuilt as t_k = t_first + k·Δt. The channel code inside the channel file is
// authoritative: when the .chn names a different code for that file's number, the file's code
// is used and a note says so. Units go to SI (parse_data_unit: "g" = 9.80665 m/s², "Nm" = N·m).
// File extensions are matched case-insensitively (.CHN, .MME).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/testdata/test_data.h"

namespace sim {

// Channel numbers and "Number of channels" run to 999: channel files are <test>.001 to .999.
inline constexpr std::size_t kIsoMmeMaxChannels = 999;

struct IsoMmeField {
  std::string value;
  int line = 0;
};

// "Name :value" header lines of any ISO-MME file (up to the first line without ':').
using IsoMmeHeader = std::map<std::string, IsoMmeField>;

struct IsoMmeChannelList {
  int declared_count = 0;              // "Number of channels"
  std::map<int, std::string> codes;    // channel number -> code
};

// One channel file -> a signal. Throws InputError (file, line) for a missing required field, a
// bad number, NOVALUE in the samples, fewer samples than "Number of samples" (truncated), a
// "Number of samples" above kMaxTestDataSamples or larger than the bytes after the header can
// hold (checked before anything is allocated), a sample beyond kMaxTestDataMagnitude, invalid
// UTF-8 or a NUL byte (with its byte offset).
TestSignal read_isomme_channel(const std::string& path);

// Channel list (.chn). Throws InputError (file, line) when malformed, when "Number of channels"
// or a channel number is not a whole number up to kIsoMmeMaxChannels, or for invalid UTF-8.
IsoMmeChannelList read_isomme_channel_list(const std::string& path);

// A whole test from its .mme (the channel list in Channel/ beside it) or from a .chn: every
// channel file that exists is read; missing ones are noted.
TestData read_isomme_test(const std::string& path);

// The header of any ISO-MME file. Throws InputError when it cannot be opened.
IsoMmeHeader read_isomme_header(const std::string& path);

// The class a channel code's last character encodes (A 1000, B 600, C 180, D 60), if any.
std::optional<int> isomme_code_cfc(const std::string& code);

}  // namespace sim
