// seatsim criteria FILE [--regulation NAME] [--units SI|English] [--json] [--fail-on-criteria]
// Injury and load criteria straight from a CSV or ISO-MME test file, without a simulation.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/command.h"
#include "app/criteria_table.h"
#include "sim/core/error.h"
#include "sim/criteria/regulation.h"
#include "sim/testdata/test_criteria.h"

namespace app {

namespace {

struct CriteriaOptions {
  std::string file;
  std::string regulation = "none";
  bool json = false;
  bool fail_on_criteria = false;
  std::string units = "SI";
  std::string decimal;  // a CSV's decimal mark: point | comma; empty: automatic
};

nlohmann::json to_json(const std::vector<sim::CriterionResult>& results, const sim::TestData& data,
                       const sim::Regulation& regulation) {
  nlohmann::json out;
  out["source"] = data.source;
  out["regulation"] = regulation.name;
  out["notes"] = data.notes;
  out["criteria"] = nlohmann::json::array();
  for (const sim::CriterionResult& r : results) {
    nlohmann::json c = {{"occupant", r.occupant}, {"id", r.id},           {"label", r.label},
                        {"value", r.value},       {"unit", r.unit},       {"channel", r.channel},
                        {"t_start", r.t_start},   {"t_end", r.t_end},     {"regulation", r.regulation}};
    c["limit"] = r.limit ? nlohmann::json(*r.limit) : nlohmann::json(nullptr);
    c["pass"] = r.limit ? nlohmann::json(r.pass()) : nlohmann::json(nullptr);  // no limit: reported, not passed
    c["status"] = !r.limit ? "reported" : r.pass() ? "pass" : "fail";
    c["margin"] = r.limit ? nlohmann::json(r.margin()) : nlohmann::json(nullptr);
    out["criteria"].push_back(std::move(c));
  }
  return out;
}

// What was read and what each channel was taken for, so a file that yields no criterion shows
// why: "24NECKUP00P2MOZP  Neck Upper Moment Z  N*m, 6000 samples  → upper_neck moment z of 24 (...)".
std::string channels_read(const sim::TestData& data) {
  const sim::CriteriaMapping mapping = sim::infer_mapping(data);
  std::ostringstream out;
  out << "read " << data.signals.size() << " channel(s):\n";
  for (const sim::TestSignal& s : data.signals) {
    out << "  " << s.name << (s.description.empty() ? "" : "  " + s.description) << "  " << s.unit << ", "
        << s.values.size() << " samples";
    const auto role = std::find_if(mapping.roles.begin(), mapping.roles.end(),
                                   [&](const sim::ChannelRole& r) { return r.channel == s.name; });
    if (role == mapping.roles.end())
      out << "  (not a criteria input)";
    else
      out << "  -> " << sim::body_name(role->body) << " " << sim::kind_name(role->kind) << " " << sim::axis_name(role->axis)
          << " of " << occupant_label(role->occupant);
    out << "\n";
  }
  return out.str();
}

int run_criteria(const CriteriaOptions& o) {
  const sim::Regulation& regulation = sim::find_regulation(o.regulation);
  const sim::TestData data = sim::read_test_data(o.file, sim::decimal_mark_from_name(o.decimal));
  const std::vector<sim::CriterionResult> results = sim::criteria_from_test_data(data, regulation);
  // The whole output is formed before any of it is printed. Names come from UTF-8-checked files,
  // but the path (and so the notes) may be any bytes: replace what is not UTF-8 rather than throw.
  std::ostringstream text;
  if (o.json) {
    text << to_json(results, data, regulation).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    text << data.source << " — " << regulation.title << "\n";
    for (const std::string& note : data.notes) text << "note: " << note << "\n";
    text << channels_read(data);  // what was read and what each channel was taken for, before what came of it
    if (results.empty())
      text << "no criterion can be computed from them: each needs its whole set of inputs (HIC the head's x, y and z "
              "accelerations, Nij the upper neck's Fz and My, the lumbar load its Fz, ...; docs/criteria.md)\n";
    else
      text << format_criteria_table(results, o.units == "english" ? sim::UnitSystem::English : sim::UnitSystem::SI);
  }
  std::cout << text.str();
  const bool failed = std::any_of(results.begin(), results.end(), [](const auto& r) { return !r.pass(); });
  return o.fail_on_criteria && failed ? kExitCriterionFailed : kExitOk;
}

}  // namespace

void add_criteria_command(CLI::App& root, const GlobalOptions& /*global*/, int& exit_code) {
  auto options = std::make_shared<CriteriaOptions>();
  CLI::App* cmd = root.add_subcommand("criteria", "Compute injury and load criteria from a CSV or ISO-MME test file");
  cmd->add_option("FILE", options->file, "test data: .csv, .mme, .chn, an ISO-MME channel file (.001 ...) or an ISO-MME "
                                        "test folder (its .mme with Channel/)")
      ->required();
  cmd->add_option("--regulation", options->regulation,
                  "limits to apply: 14cfr25.562, 14cfr23.562, 14cfr27.562, 14cfr29.562, mil-s-58095a, mil-s-85510, "
                  "fmvss208, fmvss208-5th, faa-oblique-seat, somta, none")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "print JSON instead of a table (SI units, times in s)");
  cmd->add_option("--units", options->units, "display units of the table, as a deck names them: SI (g, kN, mm, ms) or english (g, lbf, in, ms)")
      ->check(CLI::IsMember({"SI", "english"}))
      ->capture_default_str();
  cmd->add_option("--decimal", options->decimal,
                  "decimal mark of a CSV file: point or comma (default: point, or comma when cells are separated by ';' "
                  "and the first decimal number has a comma)")
      ->check(CLI::IsMember({"point", "comma"}));
  cmd->add_flag("--fail-on-criteria", options->fail_on_criteria, "exit 1 when a criterion exceeds its limit");
  cmd->callback([options, &exit_code] {
    exit_code = guarded([&] { return run_criteria(*options); });
  });
}

}  // namespace app
