// seatsim correlate REFERENCE COMPARISON [--channel NAME|REF=CMP ...] [--cfc CLASS] [--t-start S]
//                   [--t-end S] [--json]
// ISO/TS 18571 rating of comparison curves against reference curves (CSV or ISO-MME files).
// Exit 0 when every pair was rated or reported "not rated" with its reason; 2 for bad input.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/command.h"
#include "sim/core/error.h"
#include "sim/testdata/curve_pairs.h"
#include "sim/testdata/iso18571.h"
#include "sim/testdata/overlay.h"

namespace app {

namespace {

struct CorrelateOptions {
  std::string reference, comparison;
  std::vector<std::string> channels;
  std::optional<int> cfc;
  std::optional<double> t_start, t_end;
  bool json = false;
};

std::vector<double> values_for(const sim::TestSignal& s, const std::optional<int>& cfc) {
  return cfc ? sim::filtered_values(s, sim::cfc_from_class(*cfc)) : s.values;
}

// Every pair is rated, or "not rated" with the reason (null sub-scores and a "not_rated" reason
// in --json): a pair that gives no rating does not stop the others, and exits 0. The whole output
// is formed before any of it is printed, so an error never leaves half a table or half a JSON.
int run_correlate(const CorrelateOptions& o) {
  const sim::TestData ref = sim::read_test_data(o.reference);
  const sim::TestData cmp = sim::read_test_data(o.comparison);
  sim::Iso18571Options iso;
  iso.t_start = o.t_start;
  iso.t_end = o.t_end;
  nlohmann::json out = nlohmann::json::array();
  std::ostringstream text;
  for (const sim::CurvePair& p : sim::pair_signals(ref, cmp, o.channels)) {
    const sim::TestSignal& t = *ref.find(p.reference);
    const sim::TestSignal& c = *cmp.find(p.comparison);
    if (t.unit != c.unit)
      throw std::invalid_argument("'" + p.reference + "' is in " + t.unit + " but '" + p.comparison + "' in " + c.unit);
    std::optional<sim::CorrelationRating> r;
    std::string not_rated;
    try {
      r = sim::iso18571_rating(t.time, values_for(t, o.cfc), c.time, values_for(c, o.cfc), iso);
    } catch (const sim::Iso18571NotRated& e) {
      not_rated = e.reason();
    }
    if (o.json) {
      nlohmann::json j = {{"reference", p.reference}, {"comparison", p.comparison}};
      if (r) {
        j.update({{"corridor", r->corridor}, {"phase", r->phase}, {"magnitude", r->magnitude}, {"slope", r->slope},
                  {"overall", r->overall}, {"grade", r->grade}});
      } else {
        for (const char* key : {"corridor", "phase", "magnitude", "slope", "overall", "grade"}) j[key] = nullptr;
        j["not_rated"] = not_rated;
      }
      out.push_back(std::move(j));
    } else {
      text << p.reference << (p.reference == p.comparison ? "" : " vs " + p.comparison) << "\n";
      if (!r) {
        text << "  not rated: " << not_rated << "\n";
        continue;
      }
      text << std::fixed << std::setprecision(3)
           << "  Z    corridor   " << r->corridor << "\n"
           << "  E_P  phase      " << r->phase << "\n"
           << "  E_M  magnitude  " << r->magnitude << "\n"
           << "  E_S  slope      " << r->slope << "\n"
           << "  R    overall    " << r->overall << "  (" << r->grade << ")\n";
    }
  }
  // Names come from UTF-8-checked files, but a path on the command line may be any bytes:
  // replace what is not UTF-8 rather than throw (json type_error 316).
  if (o.json) text << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  std::cout << text.str();
  return kExitOk;
}

}  // namespace

void add_correlate_command(CLI::App& root, const GlobalOptions& /*global*/, int& exit_code) {
  auto options = std::make_shared<CorrelateOptions>();
  CLI::App* cmd = root.add_subcommand("correlate", "Rate curves against reference curves by ISO/TS 18571");
  cmd->add_option("REFERENCE", options->reference, "reference curves (test): .csv or ISO-MME")->required();
  cmd->add_option("COMPARISON", options->comparison, "comparison curves (simulation): .csv or ISO-MME")->required();
  cmd->add_option("--channel", options->channels, "signal to rate: NAME (in both) or REF=CMP; repeatable");
  cmd->add_option("--cfc", options->cfc, "filter both curves at this SAE J211 class first (60, 180, 600, 1000)");
  cmd->add_option("--t-start", options->t_start, "start of the evaluation interval, s");
  cmd->add_option("--t-end", options->t_end, "end of the evaluation interval, s");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->callback([options, &exit_code] {
    exit_code = guarded([&] { return run_correlate(*options); });
  });
}

}  // namespace app
