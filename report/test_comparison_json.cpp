#include "report/test_comparison_json.h"

#include "report/display_units.h"

namespace report {
namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json number_or_null(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

// A check's value or limit as text: ratios to 3 decimals, times in ms.
std::string check_number(double v, const std::string& unit) {
  return unit == "s" ? format_number(v * 1e3, 3) + " ms" : format_fixed(v, 3);
}

ordered_json thresholds_json(const sim::ValidationThresholds& t) {
  return {{"min_rating", number_or_null(t.min_rating)},
          {"max_sg_magnitude", number_or_null(t.max_sg_magnitude)},
          {"max_sg_phase", number_or_null(t.max_sg_phase)},
          {"max_sg_combined", number_or_null(t.max_sg_combined)},
          {"max_peak_difference", number_or_null(t.max_peak_difference)},
          {"max_peak_time_difference_s", number_or_null(t.max_peak_time_difference)},
          {"corridor", number_or_null(t.corridor)}};
}

ordered_json rating_json(const sim::TestOverlay& o) {
  if (!o.rating) return nullptr;
  const sim::CorrelationRating& r = *o.rating;
  return {{"Z", r.corridor}, {"EP", r.phase}, {"EM", r.magnitude}, {"ES", r.slope}, {"R", r.overall}, {"grade", r.grade},
          {"t_start_s", r.t_start}, {"t_end_s", r.t_end}, {"step_s", r.step}, {"max_shift_s", r.max_shift}};
}

}  // namespace

ordered_json overlay_json(const sim::TestOverlay& o) {
  ordered_json c{{"sim_channel", o.sim_channel}, {"test_channel", o.test_channel}, {"source", o.source},
                 {"source_sha256", o.source_sha256}, {"unit", o.unit},
                 {"cfc", o.cfc ? ordered_json(*o.cfc) : ordered_json("unfiltered")}, {"cfc_source", o.cfc_source}};
  c["rating"] = rating_json(o);
  c["not_rated"] = o.not_rated.empty() ? ordered_json(nullptr) : ordered_json(o.not_rated);
  c["sprague_geers"] = o.sprague_geers ? ordered_json{{"M", o.sprague_geers->magnitude}, {"P", o.sprague_geers->phase},
                                                      {"C", o.sprague_geers->combined}}
                                       : ordered_json(nullptr);
  if (!o.sg_not_rated.empty()) c["sprague_geers_not_rated"] = o.sg_not_rated;
  c["peak"] = o.peak ? ordered_json{{"test", o.peak->test}, {"test_time_s", o.peak->test_time}, {"sim", o.peak->sim},
                                    {"sim_time_s", o.peak->sim_time}, {"difference", o.peak->difference()},
                                    {"time_difference_s", o.peak->time_difference()}}
                     : ordered_json(nullptr);
  c["corridor_deviation"] = number_or_null(o.corridor_deviation);
  c["thresholds"] = thresholds_json(o.thresholds);
  ordered_json checks = ordered_json::array();
  for (const sim::ValidationCheck& k : o.checks)
    checks.push_back({{"metric", k.metric}, {"value", number_or_null(k.value)}, {"limit", k.limit},
                      {"at_least", k.at_least}, {"unit", k.unit}, {"status", k.status}});
  c["checks"] = checks;
  c["verdict"] = o.verdict;
  return c;
}

std::string check_message(const sim::ValidationCheck& c) {
  const std::string limit = c.at_least ? c.metric + " > " + check_number(c.limit, c.unit)
                                       : "|" + c.metric + "| ≤ " + check_number(c.limit, c.unit);
  if (!c.value) return c.metric + " not formed (limit " + limit + ")";
  return c.metric + " = " + check_number(*c.value, c.unit) + " (limit " + limit + ")";
}

}  // namespace report
