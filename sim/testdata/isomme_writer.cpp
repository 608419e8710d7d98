#include "sim/testdata/isomme_writer.h"

#include <cstdio>
#include <stdexcept>

#include "sim/core/atomic_file.h"
#include "sim/testdata/isomme_reader.h"

namespace sim {

namespace {

std::string number_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string field(const std::string& name, const std::string& value) { return name + " :" + value + "\n"; }

std::string channel_file_text(const IsoMmeChannelOut& c) {
  std::string text = field("Data format edition number", "1.6") + field("Laboratory channel code", c.lab_code) +
                     field("Customer channel code", "NOVALUE") + field("Channel code", c.code) +
                     field("Name of the channel", c.name) + field("Unit", c.unit) +
                     field("Reference system", "NOVALUE") + field("Channel frequency class", "NOVALUE") +
                     field("Time of first sample", number_text(c.first_time)) +
                     field("Sampling interval", number_text(c.interval)) +
                     field("Number of samples", std::to_string(c.values.size()));
  text.reserve(text.size() + 16 * c.values.size());
  for (const double v : c.values) text += number_text(v) + "\n";
  return text;
}

std::string channel_list_text(const IsoMmeTestOut& test) {
  std::string text = field("Data format edition number", "1.6") +
                     field("Number of channels", std::to_string(test.channels.size()));
  for (size_t k = 0; k < test.channels.size(); ++k) {
    char number[8];
    std::snprintf(number, sizeof number, "%03zu", k + 1);
    text += field(std::string("Name of channel ") + number, test.channels[k].code + " / " + test.channels[k].name);
  }
  return text;
}

}  // namespace

void write_isomme_test(const std::filesystem::path& dir, const IsoMmeTestOut& test) {
  if (test.channels.size() > kIsoMmeMaxChannels)
    throw std::invalid_argument("ISO-MME holds at most " + std::to_string(kIsoMmeMaxChannels) + " channels, got " +
                                std::to_string(test.channels.size()));
  if (test.name.empty() || test.name.find_first_of("/\\") != std::string::npos)
    throw std::invalid_argument("ISO-MME test name '" + test.name + "' must be a plain file name");
  std::string mme;
  for (const auto& [name, value] : test.fields) mme += field(name, value);
  write_file_atomic(dir / (test.name + ".mme"), mme);
  const std::filesystem::path channels = dir / "Channel";
  write_file_atomic(channels / (test.name + ".chn"), channel_list_text(test));
  for (size_t k = 0; k < test.channels.size(); ++k) {
    char ext[8];
    std::snprintf(ext, sizeof ext, ".%03zu", k + 1);
    write_file_atomic(channels / (test.name + ext), channel_file_text(test.channels[k]));
  }
}

}  // namespace sim
