#include "sim/study/responses.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "sim/io/recording_io.h"

namespace sim::study {
namespace {

using nlohmann::json;

json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

// j[key] when it is there, else an empty list (a reference: entries found in it are returned).
const json& list_at(const json& j, const char* key) {
  static const json empty = json::array();
  return j.is_object() && j.contains(key) ? j[key] : empty;
}

// The entry with this id in a summary.json list, or nullptr.
const json* find_entry(const json& list, const std::string& id) {
  if (!list.is_array()) return nullptr;
  for (const json& e : list)
    if (e.contains("id") && e["id"] == id) return &e;
  return nullptr;
}

const json* find_criterion(const json& summary, const Response& r) {
  for (const json& o : list_at(summary, "occupants"))
    if (r.occupant.empty() || o.value("name", "") == r.occupant)
      if (const json* c = find_entry(list_at(o, "criteria"), r.what)) return c;
  return nullptr;
}

// The response from summary.json, or nullopt with the reason.
// `unit`: the entry's unit, when it has one and the field is its value or limit.
std::optional<json> from_summary(const json& summary, const Response& r, std::string* why, std::string* unit) {
  if (r.source == Response::Source::Summary) {
    const json::json_pointer pointer(r.what);
    if (summary.contains(pointer)) return summary.at(pointer);
    *why = "summary.json has no " + r.what;
    return std::nullopt;
  }
  const bool criterion = r.source == Response::Source::Criterion;
  const json* entry = criterion ? find_criterion(summary, r) : find_entry(list_at(summary, "verdicts"), r.what);
  if (!entry) {
    *why = std::string("summary.json has no ") + (criterion ? "criterion '" : "verdict '") + r.what + "'" +
           (r.occupant.empty() ? "" : " of occupant '" + r.occupant + "'");
    return std::nullopt;
  }
  if (!entry->contains(r.field)) {
    *why = "'" + r.what + "' has no field '" + r.field + "'";
    return std::nullopt;
  }
  const bool measured = r.field == "value" || r.field == "limit";
  if (measured && entry->contains("unit") && (*entry)["unit"].is_string()) *unit = (*entry)["unit"];
  return (*entry)[r.field];
}

}  // namespace

double reduce_channel(const std::vector<double>& values, const std::string& measure) {
  if (values.empty()) return std::nan("");
  if (measure == "min") return *std::min_element(values.begin(), values.end());
  if (measure == "final") return values.back();
  if (measure == "peak")
    return *std::max_element(values.begin(), values.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return *std::max_element(values.begin(), values.end());
}

PointResponses read_responses(const std::filesystem::path& run_dir, const std::vector<Response>& responses) {
  const json summary = read_json(run_dir / "summary.json");
  const bool needs_channels = std::any_of(responses.begin(), responses.end(),
                                          [](const Response& r) { return r.source == Response::Source::Channel; });
  const Recording recording = needs_channels ? read_recording(run_dir) : Recording{};
  PointResponses out;
  for (const Response& r : responses) {
    std::string why, unit;
    std::optional<json> value;
    if (r.source != Response::Source::Channel) {
      value = from_summary(summary, r, &why, &unit);
    } else if (const Channel* c = recording.find(r.what)) {
      value = reduce_channel(c->values, r.measure);
      unit = c->unit;
    } else {
      why = "no channel '" + r.what + "' recorded";
    }
    out.values.push_back(value.value_or(json(nullptr)));
    if (!value) out.missing.push_back(r.name + ": " + why);
    out.units.push_back(unit);
  }
  return out;
}

}  // namespace sim::study
