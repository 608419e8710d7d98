#include "sim/io/recording_io.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/stored_precision.h"
#include "sim/io/recording_json.h"

namespace sim {
namespace {

// kStoredDigits (10) significant digits: enough for every channel's resolution, and the same text
// on every run. std::to_chars with a precision formats as printf's %.10g does, without the locale and varargs
// machinery (snprintf was 6 % of a CAMI run).
void append_number(std::string& out, double v) {
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, kStoredDigits);
  out.append(buffer, r.ptr);
}

// Groups in order of first appearance, so file contents do not depend on anything but the Recording.
std::vector<std::pair<std::string, std::vector<const Channel*>>> by_group(const Recording& r) {
  std::vector<std::pair<std::string, std::vector<const Channel*>>> groups;
  for (const Channel& c : r.channels) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == c.group; });
    if (it == groups.end()) groups.push_back({c.group, {&c}});
    else it->second.push_back(&c);
  }
  return groups;
}

// Splits "name [unit]" into its parts.
bool split_header(const std::string& cell, std::string* name, std::string* unit) {
  const size_t open = cell.rfind(" [");
  if (open == std::string::npos || cell.empty() || cell.back() != ']') return false;
  *name = cell.substr(0, open);
  *unit = cell.substr(open + 2, cell.size() - open - 3);
  return true;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

void write_channels_csv(const Recording& r, const std::filesystem::path& out_dir) {
  for (const auto& [group, channels] : by_group(r)) {
    std::string text = "time [s]";
    for (const Channel* c : channels) text += "," + c->name + " [" + c->unit + "]";
    text += "\n";
    for (size_t i = 0; i < r.time.size(); ++i) {
      append_number(text, r.time[i]);
      for (const Channel* c : channels) {
        text += ',';
        append_number(text, i < c->values.size() ? c->values[i] : 0.0);
      }
      text += '\n';
    }
    write_file_atomic(out_dir / "channels" / (group + ".csv"), text);
  }
}

void write_recording(const Recording& r, const std::filesystem::path& out_dir) {
  write_channels_csv(r, out_dir);
  nlohmann::json j;
  j["format"] = "seatsim-recording-1";
  j["scene"] = to_json(r.scene);
  j["facts"] = to_json(r.facts);
  j["channel_groups"] = nlohmann::json::array();
  for (const auto& [group, channels] : by_group(r)) {
    nlohmann::json g{{"group", group}, {"channels", nlohmann::json::array()}};
    for (const Channel* c : channels) {
      g["channels"].push_back({{"name", c->name}, {"quantity", c->quantity}});
      if (c->cfc != 0) g["channels"].back()["cfc"] = c->cfc;  // absent: as solved
    }
    j["channel_groups"].push_back(g);
  }
  j["snapshots"] = nlohmann::json::array();
  for (const Snapshot& s : r.snapshots) j["snapshots"].push_back(to_json(s));
  if (!r.film_snapshots.empty()) {  // absent without output.film_interval: such files are unchanged
    j["film_snapshots"] = nlohmann::json::array();
    for (const Snapshot& s : r.film_snapshots) j["film_snapshots"].push_back(to_json(s));
  }
  j["criteria"] = nlohmann::json::array();
  for (const CriterionResult& c : r.criteria) j["criteria"].push_back(to_json(c));
  j["structure"] = to_json(r.structure);
  j["verdicts"] = nlohmann::json::array();
  for (const Verdict& v : r.verdicts) j["verdicts"].push_back(to_json(v));
  j["warnings"] = nlohmann::json::array();
  for (const ModelWarning& w : r.warnings) j["warnings"].push_back(to_json(w));
  j["test_data"] = nlohmann::json::array();
  for (const TestOverlay& t : r.test_data) j["test_data"].push_back(to_json(t));
  write_file_atomic(out_dir / "recording.json", j.dump(1) + "\n");
}

Recording read_recording(const std::filesystem::path& out_dir, const RecordingParts& parts) {
  const std::filesystem::path json_path = out_dir / "recording.json";
  std::ifstream in(json_path);
  if (!in) throw InputError({json_path.string()}, "", "cannot open (is " + out_dir.string() + " the output of `seatsim run`?)");
  Recording r;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (j.value("format", "") != "seatsim-recording-1") throw std::invalid_argument("not a seatsim recording");
    r.scene = scene_from_json(j.at("scene"));
    r.facts = facts_from_json(j.at("facts"));
    for (const auto& s : j.at("snapshots")) r.snapshots.push_back(snapshot_from_json(s));
    for (const auto& s : j.value("film_snapshots", nlohmann::json::array())) r.film_snapshots.push_back(snapshot_from_json(s));
    for (const auto& c : j.at("criteria")) r.criteria.push_back(criterion_from_json(c));
    // Recordings written before the structure checks have none of these three.
    if (j.contains("structure")) r.structure = structure_from_json(j.at("structure"));
    for (const auto& v : j.value("verdicts", nlohmann::json::array())) r.verdicts.push_back(verdict_from_json(v));
    for (const auto& w : j.value("warnings", nlohmann::json::array())) r.warnings.push_back(warning_from_json(w));
    for (const auto& t : j.at("test_data")) r.test_data.push_back(overlay_from_json(t));
  } catch (const std::exception& e) {
    throw InputError({json_path.string()}, "", std::string("cannot read the recording: ") + e.what());
  }
  if (!parts.channels) return r;
  for (const auto& g : j.at("channel_groups")) {
    const std::string group = g.at("group");
    const std::filesystem::path csv = out_dir / "channels" / (group + ".csv");
    std::ifstream f(csv);
    if (!f) throw InputError({csv.string()}, "", "cannot open channel file");
    std::string line;
    std::getline(f, line);
    const std::vector<std::string> header = split_csv(line);
    const size_t first = r.channels.size();
    for (size_t k = 1; k < header.size(); ++k) {
      std::string name, unit;
      if (!split_header(header[k], &name, &unit))
        throw InputError({csv.string(), 1, 0}, "", "expected a header 'name [unit]', found '" + header[k] + "'");
      const nlohmann::json entry = k - 1 < g.at("channels").size() ? g.at("channels")[k - 1] : nlohmann::json::object();
      r.channels.push_back({name, unit, group, entry.value("quantity", ""), {}, entry.value("cfc", 0)});
    }
    const bool fill_time = r.time.empty();
    int line_no = 1;
    while (std::getline(f, line)) {
      ++line_no;
      const std::vector<std::string> cells = split_csv(line);
      if (cells.size() != header.size())
        throw InputError({csv.string(), line_no, 0}, "", "expected " + std::to_string(header.size()) + " values, found " +
                                                              std::to_string(cells.size()));
      if (fill_time) r.time.push_back(std::stod(cells[0]));
      for (size_t k = 1; k < cells.size(); ++k) r.channels[first + k - 1].values.push_back(std::stod(cells[k]));
    }
  }
  return r;
}

}  // namespace sim
