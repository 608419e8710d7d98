#include "report/summary_json.h"

#include <nlohmann/json.hpp>

#include "report/build_common.h"
#include "report/build_report.h"
#include "report/plot_svg.h"
#include "report/test_comparison_json.h"

namespace report {
namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json optional_number(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

ordered_json criterion_json(const sim::CriterionResult& c) {
  ordered_json j;
  j["id"] = c.id;
  j["name"] = c.label;
  j["value"] = c.value;
  j["unit"] = c.unit;
  j["limit"] = optional_number(c.limit);
  j["higher_is_worse"] = c.higher_is_worse;
  j["margin"] = c.limit ? ordered_json(c.margin()) : ordered_json(nullptr);
  j["pass"] = c.limit ? ordered_json(c.pass()) : ordered_json(nullptr);  // without a limit: reported, not passed
  j["status"] = !c.limit ? "reported" : c.pass() ? "pass" : "fail";
  j["regulation"] = c.regulation;
  j["channel"] = c.channel;
  j["cfc"] = c.cfc ? ordered_json(*c.cfc) : ordered_json("unfiltered");
  j["t_start_s"] = c.t_start;
  j["t_end_s"] = c.t_end;
  return j;
}

ordered_json verdict_json(const sim::Verdict& v) {
  ordered_json j;
  j["id"] = v.id;
  j["requirement"] = v.requirement;
  j["title"] = v.title;
  j["value"] = optional_number(v.value);
  j["limit"] = optional_number(v.limit);
  j["unit"] = v.unit;
  j["higher_is_worse"] = v.higher_is_worse;
  j["pass"] = v.pass ? ordered_json(*v.pass) : ordered_json(nullptr);
  j["status"] = sim::verdict_word(v);
  j["time_s"] = v.time;
  j["where"] = v.where;
  j["note"] = v.note;
  j["source"] = v.source;
  return j;
}

ordered_json peak_json(const sim::SectionPeak& p) {
  return {{"value", p.value}, {"time_s", p.time}, {"end", p.end == 0 ? "i" : "j"}, {"y_m", p.y}, {"z_m", p.z}};
}

// The margin table worst first, and the attachment loads.
ordered_json structure_json(const sim::StructureResult& r) {
  ordered_json elements = ordered_json::array();
  for (const sim::ElementMargin* e : sim::by_margin(r))
    elements.push_back({{"element", e->element}, {"material", e->material}, {"section", e->section},
                        {"declared_elastic", e->declared_elastic}, {"stress_Pa", peak_json(e->stress)},
                        {"strain", peak_json(e->strain)}, {"plastic_strain", e->plastic_strain},
                        {"yield_Pa", optional_number(e->yield)}, {"ultimate_Pa", optional_number(e->ultimate)},
                        {"elongation", optional_number(e->elongation)}, {"ms_yield", optional_number(e->margin_yield())},
                        {"ms_ultimate", optional_number(e->margin_ultimate())},
                        {"ms_elongation", optional_number(e->margin_elongation())}});
  ordered_json attachments = ordered_json::array();
  for (const sim::AttachmentLoad& a : r.attachments)
    attachments.push_back({{"kind", a.kind}, {"name", a.name}, {"peak_N", a.peak}, {"time_s", a.time},
                           {"force_S_N", {a.force_S.x(), a.force_S.y(), a.force_S.z()}},
                           {"allowable_N", optional_number(a.allowable)}, {"fitting_factor", a.fitting_factor},
                           {"ms", optional_number(a.margin())}});
  ordered_json permanent = ordered_json::array();
  for (const sim::PermanentSet& p : r.permanent_set)
    permanent.push_back({{"name", p.name}, {"node", p.node}, {"direction", p.direction},
                         {"displacement_S_m", {p.displacement_S.x(), p.displacement_S.y(), p.displacement_S.z()}},
                         {"value_m", p.value}, {"limit_m", optional_number(p.limit)}});
  ordered_json ruptures = ordered_json::array();
  for (const sim::RuptureEvent& e : r.ruptures)
    ruptures.push_back({{"element", e.element}, {"end", e.end}, {"cause", e.cause}, {"value", e.value},
                        {"limit", e.limit}, {"unit", e.unit}, {"time_s", e.time},
                        {"force_S_N", {e.force_S.x(), e.force_S.y(), e.force_S.z()}}, {"where", e.where}});
  return {{"assessed_until_s", r.assessed_until}, {"elements", elements}, {"attachments", attachments},
          {"permanent_set", permanent}, {"springback_failure", r.springback_failure},
          {"breakable_elements", r.breakable_elements}, {"ruptures", ruptures}};
}

// "value 1380.0 MPa, limit 441.00 MPa at t = 120.0 ms; element 12, end i ...; note", in the
// report's display units (g, kN or lbf, ms).
std::string verdict_message(const sim::Verdict& v, sim::UnitSystem units) {
  std::string m = (v.requirement.empty() ? "" : v.requirement + ": ") + v.title + ": " + sim::verdict_word(v);
  if (v.value) m += "; value " + display_value(*v.value, v.unit, units, 5);
  if (v.limit) m += ", limit " + display_value(*v.limit, v.unit, units, 5);
  if (v.value) m += " at t = " + display_value(v.time, "s", units);
  if (!v.where.empty()) m += "; " + v.where;
  if (!v.note.empty()) m += "; " + v.note;
  return m;
}

// "Lap belt tension (peak) = 4.8172 kN: reported (no limit)", "HIC (unlimited window) = 1007.0: ..."
std::string reported_message(const sim::CriterionResult& c, sim::UnitSystem units) {
  return c.label + " = " + display_value(c.value, c.unit, units, 5) + ": reported (no limit)";
}

struct Suite {
  std::string xml;
  int tests = 0, failures = 0, skipped = 0;

  // One <testcase>: passed with its message as output, failed, or skipped (not assessed, reported).
  void add(const std::string& classname, const std::string& name, const std::string& message, std::optional<bool> pass,
           const std::string& type = "requirement") {
    ++tests;
    const std::string msg = xml_escape(message);
    xml += "    <testcase classname=\"" + xml_escape(classname) + "\" name=\"" + xml_escape(name) + "\">\n";
    if (!pass) ++skipped, xml += "      <skipped message=\"" + msg + "\" />\n";
    else if (!*pass) ++failures, xml += "      <failure message=\"" + msg + "\" type=\"" + type + "\">" + msg + "</failure>\n";
    else xml += "      <system-out>" + msg + "</system-out>\n";
    xml += "    </testcase>\n";
  }
  std::string wrapped(const std::string& name) const {
    return "  <testsuite name=\"" + xml_escape(name) + "\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
           std::to_string(failures) + "\" errors=\"0\" skipped=\"" + std::to_string(skipped) + "\">\n" + xml +
           "  </testsuite>\n";
  }
};

// Every verdict as suite "requirements": a failure for a requirement not met, skipped for one
// not assessed or reported, value, limit and unit in every message.
Suite requirements_suite(const std::vector<sim::Verdict>& verdicts, sim::UnitSystem units) {
  Suite s;
  for (const sim::Verdict& v : verdicts) s.add("seatsim.requirements", v.id, verdict_message(v, units), v.pass);
  return s;
}

}  // namespace

std::string summary_json(const sim::Recording& rec) {
  const sim::RunFacts& f = rec.facts;
  const CriteriaCounts n = count_criteria(rec);
  ordered_json j;
  j["schema"] = "seatsim.summary/1";
  j["program"] = "seatsim";
  j["version"] = f.program_version;
  j["title"] = rec.scene.title;
  j["deck"] = {{"path", f.deck_path}, {"hash", f.deck_hash}, {"units", sim::unit_system_name(rec.scene.deck_units)}};
  const std::vector<sim::Verdict>& verdicts = sim::all_verdicts(rec);
  const sim::VerdictCounts vn = sim::count_verdicts(verdicts);
  const std::string verdict = sim::overall_verdict(rec);
  j["verdict"] = verdict;
  j["pass"] = verdict == "pass";
  j["rule"] = rec.facts.rule;
  j["run"] = {{"completed", f.completed()},
              {"reason", f.diverged ? "diverged: " + f.divergence_message
                         : f.interrupted ? "interrupted: " + f.interruption : std::string()},
              {"diverged", f.diverged},
              {"divergence_message", f.divergence_message},
              {"interrupted", f.interrupted},
              {"t_end_s", f.t_end},
              {"steps", f.steps},
              {"rejected_steps", f.rejected_steps},
              {"seat_lagged_solves", f.seat_lagged_solves},
              {"seat_coupling", f.seat_coupling},
              {"integrator", f.integrator},
              {"dt_min_s", f.dt_min},
              {"dt_max_s", f.dt_max}};
  j["energy_balance"] = {{"max_error_fraction", f.energy_error}};
  j["wall_time_s"] = f.wall_time;
  ordered_json pulse = ordered_json::object();
  for (const auto& [k, v] : f.pulse) pulse[k] = v;
  j["pulse"] = pulse;
  ordered_json impacts = ordered_json::array();  // SOM-TA 4.4.1, in time order
  for (const sim::RunFacts::Impact& i : f.impacts)
    impacts.push_back({{"contact", i.contact}, {"time_s", i.time}, {"approach_speed_m_s", i.speed}});
  j["impacts"] = impacts;
  if (const auto& c = f.static_collapse) {  // seat-only static analysis to collapse (14 CFR 25.561)
    // The limit load is a force, or a moment when the reference loads are moments only; its key
    // names its unit, as every key here does.
    const std::string load_key = c->limit_load_unit == "N*m" ? "limit_load_N_m" : "limit_load_N";
    j["static_collapse"] = {{"control", c->control}, {"limit_load_factor", c->limit_load_factor},
                            {load_key, c->limit_load}, {"limit_load_unit", c->limit_load_unit},
                            {"displacement_at_limit_m", c->control_at_limit}, {"limit_passed", c->limit_passed}};
  }
  j["criteria_counts"] = {{"total", n.total}, {"passed", n.passed}, {"failed", n.failed}, {"reported_only", n.reported}};
  j["verdict_counts"] = {{"total", vn.total()}, {"passed", vn.passed}, {"failed", vn.failed},
                         {"not_assessed", vn.not_assessed}, {"reported", vn.reported}};
  ordered_json vlist = ordered_json::array();
  for (const sim::Verdict& v : verdicts) vlist.push_back(verdict_json(v));
  j["verdicts"] = vlist;
  j["not_applicable"] = rec.facts.not_applicable;
  ordered_json warnings = ordered_json::array();
  for (const sim::ModelWarning& w : rec.warnings)
    warnings.push_back({{"id", w.id}, {"message", w.message}, {"time_s", w.time}, {"where", w.where}, {"ratio", w.ratio}});
  j["warnings"] = warnings;
  if (rec.structure.seat == sim::SeatStructure::FiniteElement || !rec.structure.attachments.empty())
    j["structure"] = structure_json(rec.structure);
  ordered_json occupants = ordered_json::array();
  for (const std::string& owner : criteria_owners(rec)) {
    ordered_json o;
    o["name"] = owner;
    const sim::OccupantInfo* info = nullptr;
    for (const sim::OccupantInfo& oi : rec.scene.occupants)
      if (oi.name == owner) info = &oi;
    o["model"] = info ? info->model : std::string();
    o["mass_kg"] = info ? ordered_json(info->mass) : ordered_json(nullptr);
    ordered_json list = ordered_json::array();
    bool pass = true;  // no criterion of the occupant over its limit
    for (const sim::CriterionResult& c : rec.criteria)
      if (c.occupant == owner) list.push_back(criterion_json(c)), pass = pass && c.pass();
    o["pass"] = pass;
    o["criteria"] = list;
    occupants.push_back(o);
  }
  j["occupants"] = occupants;
  ordered_json corr = ordered_json::array();
  for (const sim::TestOverlay& t : rec.test_data) corr.push_back(overlay_json(t));
  j["correlation"] = corr;
  // The test comparison's own verdict: a model's validity, apart from the run's requirements.
  j["validation"] = {{"verdict", sim::validation_verdict(rec.test_data)}, {"channels", rec.test_data.size()}};
  return j.dump(2) + "\n";
}

std::string junit_xml(const sim::Recording& rec) {
  std::string suites;
  int tests = 0, failures = 0, skipped = 0;
  auto add_suite = [&](const Suite& s, const std::string& name) {
    if (s.tests == 0) return;
    suites += s.wrapped(name);
    tests += s.tests, failures += s.failures, skipped += s.skipped;
  };
  const sim::UnitSystem units = rec.scene.deck_units;
  add_suite(requirements_suite(sim::all_verdicts(rec), units), "requirements");
  // The test comparison: a case per check of every channel (a check without its metric skipped).
  Suite validation;
  for (const sim::TestOverlay& o : rec.test_data)
    for (const sim::ValidationCheck& c : o.checks)
      validation.add("seatsim.validation." + o.sim_channel, c.metric, check_message(c) + " against " + o.test_channel,
                     c.status == "not assessed" ? std::nullopt : std::optional<bool>(c.status == "pass"), "validation");
  add_suite(validation, "validation");
  // The criteria no requirement limits, per occupant: reported, so skipped, never passed. A
  // criterion with a limit is a requirement's verdict above.
  for (const std::string& owner : criteria_owners(rec)) {
    const std::string name = owner.empty() ? "seat" : owner;
    Suite s;
    for (const sim::CriterionResult& c : rec.criteria)
      if (c.occupant == owner && !c.limit) s.add("seatsim.criteria." + name, c.id, reported_message(c, units), std::nullopt);
    add_suite(s, "reported." + name);
  }
  const sim::RunFacts& f = rec.facts;
  Suite run;
  const std::string why = f.diverged ? "diverged: " + f.divergence_message : "interrupted: " + f.interruption;
  run.add("seatsim.run", "solution_completed", f.completed() ? "completed to t = " + display_value(f.t_end, "s", units) : why,
          f.completed(), f.diverged ? "divergence" : "interrupted");
  add_suite(run, "run");
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"seatsim\" tests=\"" + std::to_string(tests) +
         "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" skipped=\"" + std::to_string(skipped) +
         "\">\n" + suites + "</testsuites>\n";
}

}  // namespace report
