// seatsim criteria FILE [--regulation NAME] [--json] [--fail-on-criteria]
// Injury and load criteria straight from a CSV or ISO-MME test file, without a simulation.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/command.h"
#include "sim/core/error.h"
#include "sim/criteria/criteria_table.h"
#include "sim/criteria/regulation.h"
#include "sim/testdata/test_criteria.h"

namespace app {

namespace {

struct CriteriaOptions {
  std::string file;
  std::string regulation = "none";
  bool json = false;
  bool fail_on_criteria = false;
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

int run_criteria(const CriteriaOptions& o) {
  const sim::Regulation& regulation = sim::find_regulation(o.regulation);
  const sim::TestData data = sim::read_test_data(o.file);
  const std::vector<sim::CriterionResult> results = sim::criteria_from_test_data(data, regulation);
  // The whole output is formed before any of it is printed. Names come from UTF-8-checked files,
  // but the path (and so the notes) may be any bytes: replace what is not UTF-8 rather than throw.
  std::ostringstream text;
  if (o.json) {
    text << to_json(results, data, regulation).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    text << data.source << " — " << regulation.title << "\n";
    for (const std::string& note : data.notes) text << "note: " << note << "\n";
    if (results.empty())
      text << "no criterion can be computed from the recognised channels\n";
    else
      text << sim::format_criteria_table(results);
  }
  std::cout << text.str();
  const bool failed = std::any_of(results.begin(), results.end(), [](const auto& r) { return !r.pass(); });
  return o.fail_on_criteria && failed ? kExitCriterionFailed : kExitOk;
}

}  // namespace

void add_criteria_command(CLI::App& root, const GlobalOptions& /*global*/, int& exit_code) {
  auto options = std::make_shared<CriteriaOptions>();
  CLI::App* cmd = root.add_subcommand("criteria", "Compute injury and load criteria from a CSV or ISO-MME test file");
  cmd->add_option("FILE", options->file, "test data: .csv, .mme, .chn or an ISO-MME channel file (.001 ...)")
      ->required();
  cmd->add_option("--regulation", options->regulation,
                  "limits to apply: 14cfr25.562, 14cfr23.562, 14cfr27.562, 14cfr29.562, mil-s-58095a, mil-s-85510, "
                  "fmvss208, fmvss208-5th, faa-oblique-seat, somta, none")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "print JSON instead of a table");
  cmd->add_flag("--fail-on-criteria", options->fail_on_criteria, "exit 1 when a criterion exceeds its limit");
  cmd->callback([options, &exit_code] {
    exit_code = guarded([&] { return run_criteria(*options); });
  });
}

}  // namespace app
