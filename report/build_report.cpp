// The single-run report: summary, manifest, pulse, frames, criteria, time histories, seat,
// correlation. Every number shown comes from the Recording; units convert only here.
#include "report/build_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "report/build_common.h"
#include "report/channel_names.h"
#include "report/head_path_section.h"
#include "report/requirements_table.h"
#include "report/structure_section.h"
#include "report/test_comparison_section.h"
#include "sim/core/display_text.h"

namespace report {
namespace {

// "completed", "diverged: ...", "interrupted: ...".
std::string outcome_text(const sim::RunFacts& f) {
  if (f.diverged) return "diverged: " + f.divergence_message;
  if (f.interrupted) return "interrupted: " + f.interruption;
  return "completed";
}

std::string percent(double fraction, int decimals = 1) {
  std::string s = format_fixed(fraction * 100.0, decimals) + " %";
  if (fraction > 0.0) s = "+" + s;
  return s;
}

sim::UnitSystem units_of(const sim::Recording& rec, const ReportOptions& opt) {
  return opt.display_units.value_or(rec.scene.deck_units);
}

Table key_value_table(std::string caption, std::vector<std::pair<std::string, std::string>> rows) {
  Table t;
  t.caption = std::move(caption);
  t.header = {"Item", "Value"};
  t.widths = {1.0, 2.6};
  t.numeric = {false, false};
  for (auto& [k, v] : rows) {
    t.rows.push_back({{k, Style::Strong}, {v}});
    t.row_fail.push_back(false);
  }
  return t;
}

// RunFacts::pulse keys (sim::solver::build_pulse) as the manifest names them.
std::string pulse_fact_name(const std::string& key) {
  static const std::pair<const char*, const char*> names[] = {
      {"delta_v", "Velocity change Δv"}, {"time_to_peak", "Time to peak"}, {"initial_velocity", "Initial velocity"},
      {"check", "Check against the standard"}, {"seating_residual_speed", "Seating residual speed"}};
  for (const auto& [k, n] : names)
    if (key == k) return n;
  std::string name = capitalize(key);
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// The solver writes pulse figures as SI text ("14.96 m/s", "0.0667 s"); shown in the report's
// units like every other value. Other text is kept as it is.
std::string pulse_fact_value(const std::string& text, sim::UnitSystem units) {
  static const std::regex number_unit(R"(^(-?[0-9.]+(?:[eE][-+]?[0-9]+)?) (m/s|s)$)");
  std::smatch m;
  if (!std::regex_match(text, m, number_unit)) return text;
  const double v = std::stod(m[1]);
  return m[2] == "s" ? ms(v) : display_value(v, "m/s", units);
}

// The preloads of the contacts and cushions that carry one; those at zero are counted, not
// listed (a three-occupant FE deck has dozens of contacts, most of them open at t = 0).
Table initial_loads_table(const std::map<std::string, double>& loads, sim::UnitSystem units) {
  Table t;
  t.caption = "Initial (1 g preload) loads at t = 0";
  t.header = {"Contact or cushion", "Load"};
  t.widths = {3.0, 1.0};
  t.numeric = {false, true};
  int unloaded = 0;
  for (const auto& [name, load] : loads) {
    if (load == 0.0) {
      ++unloaded;
      continue;
    }
    t.rows.push_back({{name, Style::Strong}, {display_value(load, "N", units)}});
    t.row_fail.push_back(false);
  }
  if (unloaded) {
    t.rows.push_back({{std::to_string(unloaded) + " other contacts and cushions", Style::Note}, {"0", Style::Note}});
    t.row_fail.push_back(false);
  }
  return t;
}

// SOM-TA's impact prediction (4.4.1): the first contact of every pair that asks for it, in time
// order, with the approach speed.
Table impacts_table(const std::vector<sim::RunFacts::Impact>& impacts, sim::UnitSystem units) {
  Table t;
  t.caption = "Impact prediction: first contacts";
  t.header = {"Contact (body / surface)", "Time", "Approach speed"};
  t.widths = {3.0, 1.0, 1.2};
  t.numeric = {false, true, true};
  for (const sim::RunFacts::Impact& i : impacts) {
    t.rows.push_back({{i.contact, Style::Strong}, {ms(i.time)}, {display_value(i.speed, "m/s", units)}});
    t.row_fail.push_back(false);
  }
  return t;
}

// A seat-only static analysis: the limit load and where the path reached it.
Table static_collapse_table(const sim::RunFacts::StaticCollapse& c, sim::UnitSystem units) {
  return key_value_table("Static analysis to collapse (displacement control)", {
      {"Driven", c.control},
      {"Limit load", display_value(c.limit_load, c.limit_load_unit, units)},
      {"Limit load factor", format_number(c.limit_load_factor, 4)},
      {"Displacement at the limit", display_value(c.control_at_limit, "m", units)},
      {"Limit point", c.limit_passed ? "passed (the load fell after it)" : "not passed while the node was pushed on"},
  });
}

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

std::string owner_title(const std::string& occupant) { return occupant.empty() ? "Seat" : "Occupant " + occupant; }

// ---------------------------------------------------------------------------------------------
// Sections
// ---------------------------------------------------------------------------------------------

Section summary_section(const sim::Recording& rec, const ReportOptions& opt) {
  const sim::UnitSystem units = units_of(rec, opt);
  Section s{"summary", "Summary", {}, false};
  if (rec.facts.diverged) {
    s.blocks.push_back(Paragraph{"DIVERGED: the solution diverged at t = " + ms(rec.facts.t_end) + ". " +
                                     rec.facts.divergence_message + " Results below cover the run up to that time.",
                                 Style::Fail});
  } else if (rec.facts.interrupted) {
    s.blocks.push_back(Paragraph{"INTERRUPTED: the run was stopped at t = " + ms(rec.facts.t_end) + " (" +
                                     rec.facts.interruption + "). Results below cover the run up to that time.",
                                 Style::Fail});
  } else if (const auto& c = rec.facts.static_collapse) {
    s.blocks.push_back(Paragraph{"Static analysis to collapse, " + std::to_string(rec.facts.steps) + " load increments: limit load " +
                                     display_value(c->limit_load, c->limit_load_unit, units_of(rec, opt)) + " (load factor " +
                                     format_number(c->limit_load_factor, 4) + ")" +
                                     (c->limit_passed ? ", limit point passed." : "; no limit point passed while the node was pushed on."),
                                 Style::Normal});
  } else {
    s.blocks.push_back(Paragraph{"The run completed to t = " + ms(rec.facts.t_end) + " in " + std::to_string(rec.facts.steps) +
                                     " steps.", Style::Normal});
  }
  // The report opens with the verdict of every requirement of the rule (requirements_table.h).
  for (Block& b : requirements_blocks(rec, units)) s.blocks.push_back(std::move(b));
  if (opt.frames.empty()) s.blocks.push_back(Paragraph{"Frames skipped: " + opt.frames_skipped_reason + ".", Style::Note});
  s.blocks.push_back(Paragraph{test_comparison_summary(rec), Style::Normal});
  return s;
}


std::string restraint_description(const sim::Recording& rec) {
  if (rec.snapshots.empty() || rec.snapshots.front().belts.empty()) return "none recorded";
  std::string s;
  for (const sim::SnapBelt& b : rec.snapshots.front().belts) s += (s.empty() ? "" : ", ") + b.name;
  return std::to_string(rec.snapshots.front().belts.size()) + " belt segments: " + s;
}

Section manifest_section(const sim::Recording& rec, const ReportOptions& opt) {
  const sim::UnitSystem units = units_of(rec, opt);
  const sim::RunFacts& f = rec.facts;
  Section s{"manifest", "Run manifest", {}, false};
  s.blocks.push_back(key_value_table("What ran", {
      {"Title", sim::shorten_for_display(rec.scene.title)},
      {"Deck", f.deck_path},
      {"Deck hash (SHA-256)", f.deck_hash},
      {"Program version", f.program_version},
      {"Deck units", sim::unit_system_name(rec.scene.deck_units)},
      {"Seat", sim::shorten_for_display(seat_description(rec))},
      {"Restraint", restraint_description(rec)},
  }));
  Table occ;
  occ.caption = "Occupants";
  occ.header = {"Name", "Model", "Mass"};
  occ.widths = {1.0, 1.6, 1.0};
  occ.numeric = {false, false, true};
  for (const sim::OccupantInfo& o : rec.scene.occupants) {
    const std::string mass = units == sim::UnitSystem::English ? format_number(o.mass / sim::kPoundMass, 4) + " lbm"
                                                               : format_number(o.mass, 4) + " kg";
    occ.rows.push_back({{o.name, Style::Strong}, {o.model}, {mass}});
    occ.row_fail.push_back(false);
  }
  if (!occ.rows.empty()) s.blocks.push_back(occ);
  if (!f.pulse.empty()) {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& [k, v] : f.pulse) rows.emplace_back(pulse_fact_name(k), pulse_fact_value(v, units));
    s.blocks.push_back(key_value_table("Crash pulse", rows));
  }
  if (f.static_collapse) {  // a static analysis has load increments, not time steps
    s.blocks.push_back(key_value_table("Solver", {
        {"Load increments", std::to_string(f.steps)},
        {"Seat solver", "displacement control (Batoz-Dhatt), Newton"},
        {"Outcome", outcome_text(f)},
    }));
  } else s.blocks.push_back(key_value_table("Solver", {
      {"Integrator", f.integrator.empty() ? "not recorded" : f.integrator},
      {"Accepted steps", std::to_string(f.steps)},
      {"Rejected steps", std::to_string(f.rejected_steps)},
      {"Seat coupling", f.seat_coupling.empty() ? "no finite-element seat" : f.seat_coupling},
      {"Seat steps under lagged loads", std::to_string(f.seat_lagged_solves)},
      {"Step size", format_number(f.dt_min * 1e6, 3) + " µs to " + format_number(f.dt_max * 1e6, 3) + " µs"},
      {"End time", ms(f.t_end)},
      {"Energy balance error", format_number(f.energy_error * 100.0, 3) + " % of the largest energy term"},
      {"Outcome", outcome_text(f)},
  }));
  if (!f.initial_loads.empty()) s.blocks.push_back(initial_loads_table(f.initial_loads, units));
  if (!f.impacts.empty()) s.blocks.push_back(impacts_table(f.impacts, units));
  if (f.static_collapse) s.blocks.push_back(static_collapse_table(*f.static_collapse, units));
  return s;
}

Section pulse_section(const sim::Recording& rec, const ReportOptions& opt) {
  Section s{"pulse", "Crash pulse", {}, true};
  for (Figure& f : pulse_figures({&rec}, {""}, units_of(rec, opt), opt.minimum_pulse)) s.blocks.push_back(std::move(f));
  if (s.blocks.empty())
    s.blocks.push_back(Paragraph{"No pulse channels (" + std::string(channels::kSledAccelX) + ", " +
                                     std::string(channels::kSledVelocityX) + ") were recorded.", Style::Note});
  return s;
}

// Snapshot index nearest to time t (frames[i] shows snapshots[i]).
size_t nearest_frame(const sim::Recording& rec, size_t nframes, double t) {
  if (rec.snapshots.size() == nframes && nframes > 0) {
    size_t best = 0;
    for (size_t i = 1; i < nframes; ++i)
      if (std::abs(rec.snapshots[i].time - t) < std::abs(rec.snapshots[best].time - t)) best = i;
    return best;
  }
  if (nframes <= 1 || rec.facts.t_end <= 0.0) return 0;
  return std::min(nframes - 1, static_cast<size_t>(std::lround(t / rec.facts.t_end * static_cast<double>(nframes - 1))));
}

std::string frame_time_label(const sim::Recording& rec, size_t i, size_t nframes) {
  if (rec.snapshots.size() == nframes) return "t = " + ms(rec.snapshots[i].time);
  return "frame " + std::to_string(i);
}

Section frames_section(const sim::Recording& rec, const ReportOptions& opt) {
  Section s{"frames", "Frames", {}, true};
  if (opt.frames.empty()) {
    s.new_page = false;  // a one-line section does not need a page of its own
    s.blocks.push_back(Paragraph{"Frames skipped: " + opt.frames_skipped_reason + ".", Style::Note});
    return s;
  }
  for (const ViewFrames& v : opt.frames) {
    if (v.frames.empty()) {
      if (!v.strip.empty())
        s.blocks.push_back(Image{"View " + v.view + ": contact sheet", v.strip, "strip_" + slug(v.view) + ".png"});
      continue;
    }
    std::vector<size_t> picks;
    const size_t n = v.frames.size();
    if (!rec.scene.strip_times.empty()) {
      for (double t : rec.scene.strip_times) picks.push_back(nearest_frame(rec, n, t));
    } else {
      const size_t k = std::min<size_t>(n, static_cast<size_t>(std::max(1, opt.max_strip_frames)));
      for (size_t j = 0; j < k; ++j) picks.push_back(k == 1 ? 0 : j * (n - 1) / (k - 1));
    }
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    FrameSheet sheet;
    sheet.view = v.view;
    sheet.caption = "View " + v.view + ": " + std::to_string(picks.size()) + " of " + std::to_string(n) + " frames";
    for (size_t i : picks) {
      char name[96];
      std::snprintf(name, sizeof name, "frame_%s_%04zu.png", slug(v.view).c_str(), i);
      sheet.items.push_back({v.frames[i], frame_time_label(rec, i, n), name});
    }
    s.blocks.push_back(sheet);
  }
  if (!opt.video_note.empty()) s.blocks.push_back(Paragraph{"Videos: " + opt.video_note + ".", Style::Note});
  return s;
}

Section criteria_section(const sim::Recording& rec, const ReportOptions& opt) {
  const sim::UnitSystem units = units_of(rec, opt);
  Section s{"criteria", "Injury and load criteria", {}, true};
  if (rec.criteria.empty()) s.blocks.push_back(Paragraph{"No criteria were evaluated.", Style::Note});
  for (const std::string& owner : criteria_owners(rec)) {
    Table t;
    t.caption = owner_title(owner);
    t.header = {"Criterion", "Regulation", "Value", "Limit", "Margin", "At", "Filter", "Result"};
    t.widths = {1.6, 1.35, 0.85, 0.85, 0.7, 0.9, 0.65, 0.65};
    t.numeric = {false, false, true, true, true, true, false, false};
    for (const sim::CriterionResult& c : rec.criteria) {
      if (c.occupant != owner) continue;
      const std::string at = c.t_end > c.t_start ? format_number(c.t_start * 1e3, 3) + "–" + format_number(c.t_end * 1e3, 3) + " ms"
                                                 : ms(c.t_start);
      const bool fail = !c.pass();
      t.rows.push_back({{c.label, Style::Strong},
                        {c.regulation},
                        {display_value(c.value, c.unit, units), fail ? Style::Fail : Style::Normal},
                        {c.limit ? display_value(*c.limit, c.unit, units) : "—"},
                        {c.limit ? percent(c.margin()) : "—", fail ? Style::Fail : Style::Normal},
                        {at},
                        {filter_text(c.cfc)},
                        verdict_cell(c)});
      t.row_fail.push_back(fail);
    }
    if (!t.rows.empty()) s.blocks.push_back(t);
  }
  s.blocks.push_back(Paragraph{"Margin = (limit − value) / limit for a maximum, (value − limit) / limit for a minimum; "
                                   "negative means the limit is exceeded. Filter: the SAE J211 channel frequency class "
                                   "the criterion's input was filtered at (none: used as recorded, e.g. a geometric "
                                   "margin).", Style::Note});
  return s;
}

const sim::TestOverlay* overlay_for(const sim::Recording& rec, const std::string& channel) {
  for (const sim::TestOverlay& o : rec.test_data)
    if (o.sim_channel == channel) return &o;
  return nullptr;
}

std::string rating_text(const sim::TestOverlay& o) {
  if (!o.rating) return "not rated";
  return "R = " + format_fixed(o.rating->overall, 3) + ", " + o.rating->grade;
}

// A criterion's limit drawn across a panel as a dashed grey line, where the limit is in the
// channel's own unit (a force limit on a force channel; not HIC on an acceleration), on the side
// of zero where the criterion found its peak (a compressive load may be negative).
std::vector<Series> limit_lines(const sim::Recording& rec, const Curve& c, sim::UnitSystem units) {
  std::vector<Series> lines;
  if (c.time.empty() || c.values.empty()) return lines;
  for (const sim::CriterionResult& r : rec.criteria) {
    if (r.channel != c.name || !r.limit || r.unit != c.unit) continue;
    const size_t at = static_cast<size_t>(std::lower_bound(c.time.begin(), c.time.end(), r.t_start) - c.time.begin());
    const double side = c.values[std::min(at, c.values.size() - 1)] < 0.0 ? -1.0 : 1.0;
    Series line = to_series({c.name, c.unit, {c.time.front(), c.time.back()}, {side * *r.limit, side * *r.limit}}, units,
                            {0.45, 0.45, 0.45}, Dash::Dashed,
                            "limit: " + r.label + (r.regulation.empty() ? "" : " (" + r.regulation + ")"));
    line.width = 1.0;
    line.role = SeriesRole::Reference;
    lines.push_back(std::move(line));
  }
  return lines;
}

Section time_history_section(const sim::Recording& rec, const ReportOptions& opt) {
  const sim::UnitSystem units = units_of(rec, opt);
  Section s{"time_histories", "Time histories", {}, true};
  const std::vector<Panel> panels = collect_panels(rec);
  if (!panels.empty())
    s.blocks.push_back(Paragraph{"Simulated curves are plotted as solved, unfiltered (an output point that names a filter class: "
                                 "at that class, in its legend), one sample every " +
                                     display_value(rec.time.size() > 1 ? rec.time[1] - rec.time[0] : 0.0, "s", units) +
                                     "; a curve with a test overlaid is shown, like its test, at the class the "
                                     "comparison filtered both at (in its legend). The criteria filter their inputs "
                                     "at the classes in the criteria table.",
                                 Style::Note});
  for (const Panel& p : panels) {
    PlotSpec plot{p.title, "Time [ms]", axis_label(p.quantity, p.curves.front().unit, units), {}, true};
    int color = 0;
    for (const Curve& c : p.curves) {
      const Rgb rgb = palette(color++);
      const sim::TestOverlay* o = overlay_for(rec, c.name);
      if (!o) {
        plot.series.push_back(to_series(c, units, rgb, Dash::Solid, c.cfc ? c.name + " (CFC " + std::to_string(c.cfc) + ")" : c.name));
      } else {
        // Under a test, the simulated curve as it was rated: at the comparison's class.
        const std::string filter = o->cfc ? filter_text(o->cfc) : "unfiltered";
        const bool rated = o->sim_values.size() == c.time.size();
        const Curve compared = rated ? Curve{c.name, c.unit, c.time, o->sim_values} : c;
        plot.series.push_back(to_series(compared, units, rgb, Dash::Solid, c.name + " (" + filter + ")"));
        Series t = to_series({o->test_channel, o->unit, o->time, o->values}, units, rgb, Dash::Dashed,
                             "test " + o->test_channel + " (" + filter + "; " + rating_text(*o) + ")");
        t.width = 1.1;
        t.role = SeriesRole::Test;
        plot.series.push_back(std::move(t));
      }
    }
    const size_t ncurves_and_tests = plot.series.size();
    for (const Curve& c : p.curves)
      for (Series& line : limit_lines(rec, c, units)) plot.series.push_back(std::move(line));
    const bool has_test = ncurves_and_tests > p.curves.size();
    s.blocks.push_back(Figure{p.id, p.title + (has_test ? "; dashed: test, with its ISO/TS 18571 rating" : ""), plot});
  }
  if (panels.empty()) s.blocks.push_back(Paragraph{"No channels match the report's naming convention.", Style::Note});
  const auto rest = unplotted_channels(rec, panels);
  if (!rest.empty()) {
    Table t;
    t.caption = "Other channels (not plotted, or 0 throughout): peaks";
    t.header = {"Channel", "Group", "Minimum", "Maximum"};
    t.widths = {2.8, 1.1, 0.9, 0.9};
    t.numeric = {false, false, true, true};
    for (const sim::Channel* ch : rest) {
      // NaN marks samples without a value (an impact-prediction gap out of range): not a peak.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (double v : ch->values)
        if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      if (ch->values.empty()) continue;
      const bool none = !(lo <= hi);  // every sample NaN
      t.rows.push_back({{ch->name}, {ch->group}, {none ? "—" : display_value(lo, ch->unit, units)},
                        {none ? "—" : display_value(hi, ch->unit, units)}});
      t.row_fail.push_back(false);
    }
    if (!t.rows.empty()) s.blocks.push_back(t);
  }
  return s;
}

// The side view frame to show the deformed seat: a view named "side" or with a left/right preset.
const ViewFrames* side_view(const sim::Recording& rec, const ReportOptions& opt) {
  for (const ViewFrames& v : opt.frames) {
    if (v.frames.empty()) continue;
    if (v.view == "side") return &v;
    for (const sim::ViewSpec& spec : rec.scene.views)
      if (spec.name == v.view && (spec.preset == "left" || spec.preset == "right")) return &v;
  }
  return nullptr;
}

struct ElementPeak {
  double stress = 0.0, stress_time = 0.0, strain = 0.0;
  bool absorber = false;
};

std::map<int, ElementPeak> element_peaks(const sim::Recording& rec) {
  std::map<int, ElementPeak> peaks;
  for (const sim::Snapshot& snap : rec.snapshots)
    for (const sim::SnapBeam& b : snap.beams) {
      ElementPeak& p = peaks[b.element];
      p.absorber = p.absorber || b.is_absorber;
      if (std::abs(b.stress) > p.stress) p.stress = std::abs(b.stress), p.stress_time = snap.time;
      p.strain = std::max(p.strain, b.plastic_strain);
    }
  return peaks;
}

Figure deformed_shape_figure(const sim::Recording& rec, sim::UnitSystem units, const std::map<int, ElementPeak>& peaks) {
  const DisplayUnit len = display_unit("m", units);
  ShapeSpec shape;
  shape.title = "Seat, side projection at t = " + ms(rec.snapshots.back().time);
  shape.x_label = "x (forward) [" + len.label + "]";
  shape.y_label = "z (up) [" + len.label + "]";
  shape.color_label = "max plastic strain [%]";
  auto project = [&](const sim::SnapBeam& b, double value) {
    ShapeBeam sb{b.element, {}, value, b.is_absorber};
    for (const Eigen::Vector3d& p : b.centerline_W) sb.points.emplace_back(p.x() * len.scale, p.z() * len.scale);
    return sb;
  };
  for (const sim::SnapBeam& b : rec.snapshots.front().beams) shape.initial.push_back(project(b, 0.0));
  for (const sim::SnapBeam& b : rec.snapshots.back().beams) {
    const double strain = peaks.count(b.element) ? peaks.at(b.element).strain * 100.0 : 0.0;
    shape.final.push_back(project(b, strain));
    shape.color_max = std::max(shape.color_max, strain);
  }
  if (shape.color_max <= 0.0) shape.color_max = 1.0;
  Figure f{"seat_deformed", "Deformed seat (x–z side projection, world frame): grey dashed initial, coloured by peak plastic strain; "
                            "dotted: energy absorbers", shape};
  f.height = 300.0;
  return f;
}

Section seat_section(const sim::Recording& rec, const ReportOptions& opt) {
  const sim::UnitSystem units = units_of(rec, opt);
  Section s{"seat", "Seat results", {}, true};
  const std::map<int, ElementPeak> peaks = element_peaks(rec);
  if (const ViewFrames* v = side_view(rec, opt)) {
    s.blocks.push_back(Image{"Deformed shape, view " + v->view + ", last frame" +
                                 (rec.snapshots.empty() ? "" : " (t = " + ms(rec.snapshots.back().time) + ")"),
                             v->frames.back(), "deformed_" + slug(v->view) + ".png"});
  } else if (!rec.snapshots.empty() && !rec.snapshots.back().beams.empty()) {
    s.blocks.push_back(deformed_shape_figure(rec, units, peaks));
  } else {
    s.blocks.push_back(Paragraph{"No seat beams were recorded (rigid seat).", Style::Note});
  }
  Table r;
  r.caption = "Support reactions (channels of group \"" + std::string(channels::kSeatReactionsGroup) + "\")";
  r.header = {"Channel", "Maximum", "At", "Minimum", "At"};
  r.widths = {2.0, 1.0, 0.8, 1.0, 0.8};
  r.numeric = {false, true, true, true, true};
  for (const sim::Channel& ch : rec.channels) {
    if (ch.group != channels::kSeatReactionsGroup || ch.values.empty()) continue;
    const auto lo = std::min_element(ch.values.begin(), ch.values.end());
    const auto hi = std::max_element(ch.values.begin(), ch.values.end());
    auto at = [&](auto it) {
      const size_t i = static_cast<size_t>(it - ch.values.begin());
      return i < rec.time.size() ? ms(rec.time[i]) : std::string("—");
    };
    r.rows.push_back({{ch.name}, {display_value(*hi, ch.unit, units)}, {at(hi)}, {display_value(*lo, ch.unit, units)}, {at(lo)}});
    r.row_fail.push_back(false);
  }
  if (!r.rows.empty()) s.blocks.push_back(r);
  else s.blocks.push_back(Paragraph{"No seat reaction channels were recorded.", Style::Note});
  return s;
}

}  // namespace

CriteriaCounts count_criteria(const sim::Recording& rec) {
  CriteriaCounts n;
  for (const sim::CriterionResult& c : rec.criteria) {
    ++n.total;
    if (!c.limit) ++n.reported;
    else if (c.pass()) ++n.passed;
    else ++n.failed;
  }
  return n;
}

Document build_document(const sim::Recording& rec, const ReportOptions& opt) {
  Document d;
  // Shown on every page: cut to kMaxShownTitleChars (summary.json keeps the whole text).
  d.title = sim::shorten_for_display(opt.title.empty() ? (rec.scene.title.empty() ? "seatsim run" : rec.scene.title)
                                                       : opt.title);
  d.subtitle = sim::shorten_for_display(rec.scene.subtitle);
  d.program = "seatsim " + rec.facts.program_version;
  d.deck_hash = rec.facts.deck_hash;
  const std::string verdict = sim::overall_verdict(rec);
  d.pass = verdict == "pass";
  d.verdict = upper(verdict);
  d.sections.push_back(summary_section(rec, opt));
  d.sections.push_back(manifest_section(rec, opt));
  d.sections.push_back(pulse_section(rec, opt));
  d.sections.push_back(frames_section(rec, opt));
  d.sections.push_back(criteria_section(rec, opt));
  d.sections.push_back(time_history_section(rec, opt));
  d.sections.push_back(seat_section(rec, opt));
  if (Section hp = head_path_section(rec, units_of(rec, opt)); !hp.title.empty()) d.sections.push_back(std::move(hp));
  if (Section st = structure_section(rec, units_of(rec, opt)); !st.title.empty()) d.sections.push_back(std::move(st));
  if (!rec.test_data.empty()) d.sections.push_back(test_comparison_section(rec, units_of(rec, opt)));
  return d;
}

}  // namespace report
