#include "report/test_comparison_section.h"

#include <cctype>
#include <cmath>
#include <set>

#include "report/build_common.h"
#include "report/cross_plot.h"
#include "report/display_units.h"
#include "report/test_comparison_json.h"

namespace report {
namespace {

std::string upper_text(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

std::string fixed3(const std::optional<double>& v) { return v ? format_fixed(*v, 3) : "—"; }

// Where each compared curve came from and how its rating was formed.
Table provenance_table(const sim::Recording& rec) {
  Table t;
  t.caption = "How each rating was formed: the filter both curves had, common grid, step, largest time shift tried";
  t.header = {"Simulation channel", "Test channel", "Test file", "Filter", "Interval", "Step", "Allowed shift"};
  t.widths = {1.8, 1.4, 1.2, 1.2, 1.3, 0.75, 0.85};
  t.numeric = {false, false, false, false, true, true, true};
  for (const sim::TestOverlay& o : rec.test_data) {
    const bool r = o.rating.has_value();
    const std::string filter = (o.cfc ? filter_text(o.cfc) : "unfiltered") + " (" + o.cfc_source + ")";
    t.rows.push_back({{o.sim_channel}, {o.test_channel}, {o.source}, {filter},
                      {r ? format_number(o.rating->t_start * 1e3, 4) + "–" + format_number(o.rating->t_end * 1e3, 4) + " ms" : "—"},
                      {r ? format_number(o.rating->step * 1e6, 4) + " µs" : "—"},
                      {r ? format_number(o.rating->max_shift * 1e3, 4) + " ms" : "—"}});
    t.row_fail.push_back(false);
  }
  return t;
}

Table iso_table(const sim::Recording& rec) {
  Table t;
  t.caption = "ISO/TS 18571 ratings: Z corridor, EP phase, EM magnitude, ES slope, R overall";
  t.header = {"Simulation channel", "Test channel", "Z", "EP", "EM", "ES", "R", "Grade"};
  t.widths = {2.0, 1.9, 0.55, 0.55, 0.55, 0.55, 0.6, 0.9};
  t.numeric = {false, false, true, true, true, true, true, false};
  for (const sim::TestOverlay& o : rec.test_data) {
    if (!o.rating) {
      t.rows.push_back({{o.sim_channel}, {o.test_channel}, {"—"}, {"—"}, {"—"}, {"—"}, {"—"}, {"not rated", Style::Note}});
    } else {
      const sim::CorrelationRating& r = *o.rating;
      const Style grade = grade_style(r.grade);
      t.rows.push_back({{o.sim_channel}, {o.test_channel}, {format_fixed(r.corridor, 3)}, {format_fixed(r.phase, 3)},
                        {format_fixed(r.magnitude, 3)}, {format_fixed(r.slope, 3)}, {format_fixed(r.overall, 3), Style::Strong},
                        {r.grade, grade}});
    }
    t.row_fail.push_back(false);
  }
  return t;
}

// Sprague–Geers, peaks (in the deck's display units), corridor deviation and the verdict.
Table validation_table(const sim::Recording& rec, sim::UnitSystem units) {
  Table t;
  t.caption = "Validation metrics and verdict per channel";
  t.header = {"Simulation channel", "SG M", "SG P", "SG C", "Peak test / sim", "Peak diff.", "Peak time diff.", "Corridor dev.", "Verdict"};
  t.widths = {1.7, 0.65, 0.6, 0.6, 1.5, 0.7, 0.8, 0.75, 0.85};
  t.numeric = {false, true, true, true, true, true, true, true, false};
  for (const sim::TestOverlay& o : rec.test_data) {
    const std::optional<sim::SpragueGeers>& sg = o.sprague_geers;
    const std::optional<sim::PeakComparison>& p = o.peak;
    t.rows.push_back({{o.sim_channel},
                      {fixed3(sg ? std::optional(sg->magnitude) : std::nullopt)},
                      {fixed3(sg ? std::optional(sg->phase) : std::nullopt)},
                      {fixed3(sg ? std::optional(sg->combined) : std::nullopt)},
                      {p ? display_value(p->test, o.unit, units) + " / " + display_value(p->sim, o.unit, units) : "—"},
                      {p ? format_fixed(p->difference() * 100.0, 1) + " %" : "—"},
                      {p ? format_number(p->time_difference() * 1e3, 3) + " ms" : "—"},
                      {o.corridor_deviation ? format_fixed(*o.corridor_deviation * 100.0, 1) + " %" : "—"},
                      {o.verdict, verdict_style(o.verdict)}});
    t.row_fail.push_back(o.verdict == "fail");
  }
  return t;
}

// Every check that did not pass, said in words below the table.
std::string failed_checks(const sim::Recording& rec) {
  std::string text;
  for (const sim::TestOverlay& o : rec.test_data)
    for (const sim::ValidationCheck& c : o.checks)
      if (c.status != "pass") text += (text.empty() ? "" : "; ") + o.sim_channel + ": " + check_message(c) + ", " + c.status;
  return text;
}

// The thresholds in force, once when every channel has the same (the usual case).
std::string thresholds_text(const sim::ValidationThresholds& t) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (t.min_rating) add("R > " + format_fixed(*t.min_rating, 2));
  if (t.max_sg_magnitude) add("|SG M| ≤ " + format_fixed(*t.max_sg_magnitude, 2));
  if (t.max_sg_phase) add("SG P ≤ " + format_fixed(*t.max_sg_phase, 2));
  if (t.max_sg_combined) add("SG C ≤ " + format_fixed(*t.max_sg_combined, 2));
  if (t.max_peak_difference) add("|peak diff.| ≤ " + format_fixed(*t.max_peak_difference * 100.0, 1) + " %");
  if (t.max_peak_time_difference) add("|peak time diff.| ≤ " + format_number(*t.max_peak_time_difference * 1e3, 3) + " ms");
  if (t.corridor) add("corridor ± " + format_fixed(*t.corridor * 100.0, 1) + " % of the test peak");
  return s.empty() ? "none (every channel is reported, not judged)" : s;
}

}  // namespace

std::string test_comparison_summary(const sim::Recording& rec) {
  if (rec.test_data.empty()) return "No test data were given; there is no test comparison.";
  int failed = 0;
  for (const sim::TestOverlay& o : rec.test_data) failed += o.verdict == "fail";
  return std::to_string(rec.test_data.size()) + " test channels are compared (ISO/TS 18571, Sprague–Geers, peaks): "
         "validation verdict " + upper_text(sim::validation_verdict(rec.test_data)) +
         (failed ? " (" + std::to_string(failed) + " of " + std::to_string(rec.test_data.size()) + " channels failed)" : "") + ".";
}

Style grade_style(const std::string& grade) {
  return grade == "poor" ? Style::Fail : grade == "excellent" || grade == "good" ? Style::Pass : Style::Normal;
}

Style verdict_style(const std::string& verdict) {
  return verdict == "fail" ? Style::Fail : verdict == "pass" ? Style::Pass : Style::Note;
}

Section test_comparison_section(const sim::Recording& rec, sim::UnitSystem units) {
  Section s{"correlation", "Comparison with the test", {}, true};
  s.blocks.push_back(Paragraph{test_comparison_summary(rec), Style::Strong});
  std::set<std::pair<std::string, std::string>> files;
  for (const sim::TestOverlay& o : rec.test_data) files.insert({o.source, o.source_sha256});
  for (const auto& [name, hash] : files)
    s.blocks.push_back(Paragraph{"Test file " + name + ", SHA-256 " + (hash.empty() ? "not recorded" : hash) + ".", Style::Normal});
  s.blocks.push_back(provenance_table(rec));
  s.blocks.push_back(iso_table(rec));
  std::string reasons;
  for (const sim::TestOverlay& o : rec.test_data)
    if (!o.rating && !o.not_rated.empty())
      reasons += (reasons.empty() ? "" : "; ") + o.sim_channel + " against " + o.test_channel + ": " + o.not_rated;
  if (!reasons.empty()) s.blocks.push_back(Paragraph{"Not rated: " + reasons + ".", Style::Note});
  s.blocks.push_back(Paragraph{"Grades: excellent R > 0.94, good R > 0.80, fair R > 0.58, poor otherwise (ISO/TS 18571:2014).",
                               Style::Note});
  s.blocks.push_back(validation_table(rec, units));
  std::set<std::string> thresholds;
  for (const sim::TestOverlay& o : rec.test_data) thresholds.insert(o.sim_channel + ": " + thresholds_text(o.thresholds));
  std::set<std::string> distinct;
  for (const sim::TestOverlay& o : rec.test_data) distinct.insert(thresholds_text(o.thresholds));
  std::string judged = distinct.size() == 1 ? *distinct.begin() : "";
  if (distinct.size() > 1)
    for (const std::string& t : thresholds) judged += (judged.empty() ? "" : "; ") + t;
  s.blocks.push_back(Paragraph{"Thresholds: " + judged + ". Defaults: R > 0.80 (ISO/TS 18571's 'good'), |SG M| ≤ 0.40 and "
                               "SG P ≤ 0.40 (NCHRP Web-Only Document 179); the deck's test_data[i].validation sets them. "
                               "SG: Sprague–Geers magnitude M, phase P, combined C; peak difference (sim − test) / |test|; "
                               "corridor deviation: max |sim − test| / |test peak|.", Style::Note});
  if (const std::string f = failed_checks(rec); !f.empty()) s.blocks.push_back(Paragraph{"Not passed: " + f + ".", Style::Note});
  for (const sim::TestOverlay& o : rec.test_data)
    if (o.cross_plot)
      if (std::optional<Figure> f = cross_plot_figure(rec, o, units)) s.blocks.push_back(std::move(*f));
  return s;
}

}  // namespace report
