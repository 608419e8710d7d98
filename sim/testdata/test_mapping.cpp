#include "sim/testdata/test_mapping.h"

#include <filesystem>
#include <optional>

#include "sim/core/sha256.h"
#include "sim/core/units.h"
#include "sim/testdata/overlay.h"

namespace sim {
namespace {

// "acceleration (m/s^2)", or the unit alone when no quantity has it as SI unit.
std::string quantity_text(const std::string& si_unit) {
  for (int q = static_cast<int>(Quantity::Dimensionless); q <= static_cast<int>(Quantity::InverseAngle); ++q) {
    const QuantityInfo& info = quantity_info(static_cast<Quantity>(q));
    if (si_unit == info.si_unit) return std::string(info.name) + " (" + si_unit + ")";
  }
  return si_unit;
}

// The names a file holds, for the message that a mapped one is not among them (at most 12).
std::string listed(const TestData& data) {
  std::string names;
  for (size_t i = 0; i < data.signals.size() && i < 12; ++i) names += (i ? ", " : "") + data.signals[i].name;
  if (data.signals.size() > 12) names += ", ... (" + std::to_string(data.signals.size()) + " in all)";
  return names.empty() ? "none" : names;
}

}  // namespace

std::pair<std::optional<Cfc>, std::string> comparison_class(const TestChannelMap& m, const TestSignal& signal) {
  if (m.cfc) return {*m.cfc == 0 ? std::nullopt : std::optional<Cfc>(cfc_from_class(*m.cfc)), "deck"};
  if (const std::optional<Cfc> own = signal.recorded_cfc ? standard_cfc(*signal.recorded_cfc) : std::nullopt)
    return {own, "test file"};
  return {std::nullopt, "none named"};
}

void check_test_mapping(const TestData& data, std::span<const TestChannelMap> map, const Recording& rec) {
  const std::string file = std::filesystem::path(data.source).filename().string();
  for (const TestChannelMap& m : map) {
    const TestSignal* signal = data.find(m.test);
    if (!signal)
      throw InputError(m.test_at, m.key + ".test", "expected a channel of " + file + ", found '" + m.test +
                                                       "' (the file holds: " + listed(data) + ")");
    const Channel* channel = rec.find(m.sim);
    if (!channel) throw InputError(m.sim_at, m.key + ".sim", "expected a simulated channel, found '" + m.sim + "'");
    if (signal->unit == "1" && channel->unit != "1")
      throw InputError(m.test_at, m.key + ".test", "expected a test channel in " + quantity_text(channel->unit) +
                                                       " or a unit of its dimension, found '" + m.test + "' without a unit in " +
                                                       file + " (write its header cell as 'name [unit]')");
    if (signal->unit != channel->unit)
      throw InputError(m.sim_at, m.key + ".sim",
                       "expected a channel of the test channel's quantity, " + quantity_text(signal->unit) + " ('" +
                           m.test + "' in " + file + "), found '" + m.sim + "', " + quantity_text(channel->unit));
  }
}

void add_test_overlays(const TestData& data, std::span<const TestChannelMap> map, Recording& rec) {
  check_test_mapping(data, map, rec);
  const std::string file = std::filesystem::path(data.source).filename().string();
  const std::string hash = sha256_of_file(data.source);
  for (const TestChannelMap& m : map) {
    const TestSignal& signal = *data.find(m.test);
    const auto [cfc, who] = comparison_class(m, signal);
    rec.test_data.push_back(make_overlay(signal, m.sim, rec.time, cfc));
    rec.test_data.back().cfc = cfc ? std::optional<int>(static_cast<int>(*cfc)) : std::nullopt;
    rec.test_data.back().cfc_source = who;
    rec.test_data.back().source = file;
    rec.test_data.back().thresholds = m.thresholds;
    rec.test_data.back().cross_plot = m.cross_plot;
    rec.test_data.back().source_sha256 = hash;
  }
}

}  // namespace sim
