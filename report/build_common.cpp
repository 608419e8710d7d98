#include "report/build_common.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "report/channel_names.h"

namespace report {

bool glob_match(std::string_view p, std::string_view t) {
  // Iterative matcher with one backtrack point per '*' (linear in practice for channel names).
  size_t pi = 0, ti = 0, star = std::string_view::npos, mark = 0;
  while (ti < t.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      mark = ti;
    } else if (pi < p.size() && p[pi] == t[ti]) {
      ++pi, ++ti;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      ti = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

std::string slug(std::string_view text) {
  std::string s;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    s += ok ? c : '_';
  }
  return s;
}

std::string capitalize(std::string_view text) {
  std::string s(text);
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

namespace {

std::string replace_occ(std::string_view pattern, std::string_view occ) {
  std::string s(pattern);
  const std::string key = "{occ}";
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + occ.size())) s.replace(at, key.size(), occ);
  return s;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// For every "<base>.x" with "<base>.y" and "<base>.z" but no "<base>.res", appends |(x, y, z)|,
// placed before the components so the resultant leads the legend.
void add_resultants(std::vector<Curve>& curves) {
  std::vector<Curve> out;
  std::set<std::string> done;
  for (const Curve& c : curves) {
    if (!ends_with(c.name, ".x")) continue;
    const std::string base = c.name.substr(0, c.name.size() - 2);
    auto find = [&](const std::string& n) -> const Curve* {
      for (const Curve& d : curves)
        if (d.name == n) return &d;
      return nullptr;
    };
    const Curve* y = find(base + ".y");
    const Curve* z = find(base + ".z");
    if (!y || !z || find(base + ".res") || done.count(base)) continue;
    Curve r{base + ".res", c.unit, c.time, std::vector<double>(c.values.size())};
    const size_t n = std::min({c.values.size(), y->values.size(), z->values.size()});
    r.values.resize(n);
    for (size_t i = 0; i < n; ++i) r.values[i] = std::sqrt(c.values[i] * c.values[i] + y->values[i] * y->values[i] + z->values[i] * z->values[i]);
    done.insert(base);
    out.push_back(std::move(r));
  }
  curves.insert(curves.begin(), out.begin(), out.end());
}

// A curve that is 0 at every sample says nothing on a plot (a belt part never loaded, a lateral
// component of a symmetric run): it goes to the "other channels" table, where its 0 peaks show,
// unless a test curve is overlaid on it.
void drop_identically_zero(std::vector<Curve>& curves, const sim::Recording& rec) {
  const auto overlaid = [&](const std::string& name) {
    return std::any_of(rec.test_data.begin(), rec.test_data.end(), [&](const sim::TestOverlay& o) { return o.sim_channel == name; });
  };
  std::erase_if(curves, [&](const Curve& c) {
    return std::all_of(c.values.begin(), c.values.end(), [](double v) { return v == 0.0; }) && !overlaid(c.name);
  });
}

// Resultants first, then components in name order (x, y, z), then the rest by name.
int curve_rank(const Curve& c) {
  if (ends_with(c.name, ".res")) return 0;
  if (ends_with(c.name, ".x") || ends_with(c.name, ".y") || ends_with(c.name, ".z")) return 1;
  return 2;
}

}  // namespace

std::vector<Panel> collect_panels(const sim::Recording& rec) {
  std::vector<Panel> panels;
  std::vector<std::string> occupants;
  for (const sim::OccupantInfo& o : rec.scene.occupants) occupants.push_back(o.name);
  for (const channels::Topic& topic : channels::kTopics) {
    const std::vector<std::string> owners = topic.per_occupant ? occupants : std::vector<std::string>{""};
    for (const std::string& occ : owners) {
      const std::string name_pattern = replace_occ(topic.name, occ);
      Panel panel;
      panel.id = std::string(topic.id) + (occ.empty() ? "" : "_" + slug(occ));
      panel.title = replace_occ(topic.title, occ);
      panel.quantity = std::string(topic.quantity);
      for (const sim::Channel& ch : rec.channels) {
        if (!topic.group.empty() && !glob_match(replace_occ(topic.group, occ), ch.group)) continue;
        if (!topic.quantity.empty() && ch.quantity != topic.quantity) continue;
        if (!glob_match(name_pattern, ch.name)) continue;
        panel.curves.push_back({ch.name, ch.unit, rec.time, ch.values, ch.cfc});
      }
      if (topic.add_resultant) add_resultants(panel.curves);
      drop_identically_zero(panel.curves, rec);
      if (panel.curves.empty()) continue;
      std::stable_sort(panel.curves.begin(), panel.curves.end(), [](const Curve& a, const Curve& b) {
        return curve_rank(a) != curve_rank(b) ? curve_rank(a) < curve_rank(b) : a.name < b.name;
      });
      const size_t per = channels::kMaxSeriesPerPanel;
      const size_t parts = (panel.curves.size() + per - 1) / per;
      if (parts <= 1) {
        panels.push_back(std::move(panel));
        continue;
      }
      for (size_t k = 0; k < parts; ++k) {
        Panel part{panel.id + "_" + std::to_string(k + 1),
                   panel.title + " (" + std::to_string(k + 1) + " of " + std::to_string(parts) + ")", panel.quantity, {}};
        for (size_t i = k * per; i < std::min(panel.curves.size(), (k + 1) * per); ++i) part.curves.push_back(panel.curves[i]);
        panels.push_back(std::move(part));
      }
    }
  }
  return panels;
}

std::vector<const sim::Channel*> unplotted_channels(const sim::Recording& rec, const std::vector<Panel>& panels) {
  std::set<std::string> shown;
  for (const Panel& p : panels)
    for (const Curve& c : p.curves) shown.insert(c.name);
  shown.insert(std::string(channels::kSledAccelX));
  shown.insert(std::string(channels::kSledVelocityX));
  std::vector<const sim::Channel*> out;
  for (const sim::Channel& ch : rec.channels)
    if (!shown.count(ch.name)) out.push_back(&ch);
  // Grouped as the channel files are: a recording read back from them lists its channels file by
  // file, a fresh run in the order they were added; within a group the two orders agree.
  std::stable_sort(out.begin(), out.end(), [](const sim::Channel* a, const sim::Channel* b) { return a->group < b->group; });
  return out;
}

Series to_series(const Curve& c, sim::UnitSystem units, Rgb color, Dash dash, std::string label) {
  const DisplayUnit du = display_unit(c.unit, units);
  const double ts = time_display_unit().scale;
  Series s;
  s.label = std::move(label);
  s.color = color;
  s.dash = dash;
  const size_t n = std::min(c.time.size(), c.values.size());
  s.x.resize(n);
  s.y.resize(n);
  for (size_t i = 0; i < n; ++i) {
    s.x[i] = c.time[i] * ts;
    s.y[i] = c.values[i] * du.scale;
  }
  return s;
}

std::string channel_quantity(const sim::Recording& rec, std::string_view channel) {
  for (const sim::Channel& c : rec.channels)
    if (c.name == channel) return c.quantity;
  return "";
}

std::string axis_label(std::string_view quantity, std::string_view si_unit, sim::UnitSystem units) {
  const DisplayUnit du = display_unit(si_unit, units);
  const std::string q = quantity.empty() ? "Value" : capitalize(quantity);
  return du.label.empty() ? q : q + " [" + du.label + "]";
}

std::string ms(double t) { return format_number(t * 1e3, 3) + " ms"; }

std::string filter_text(const std::optional<int>& cfc) { return cfc ? "CFC " + std::to_string(*cfc) : "none"; }

Cell verdict_cell(const sim::CriterionResult& c) {
  if (!c.limit) return {"reported", Style::Note};
  return c.pass() ? Cell{"pass", Style::Pass} : Cell{"FAIL", Style::Fail};
}

std::vector<std::string> criteria_owners(const sim::Recording& rec) {
  std::vector<std::string> owners;
  for (const sim::OccupantInfo& o : rec.scene.occupants) owners.push_back(o.name);
  for (const sim::CriterionResult& c : rec.criteria)
    if (std::find(owners.begin(), owners.end(), c.occupant) == owners.end()) owners.push_back(c.occupant);
  return owners;
}

namespace {

// The sled channel `prefix` + ".x" when direction_S is x, else the projection
// Σ_k direction_S[k] · (prefix + "." + axis k) named "prefix · u"; nullopt when a needed axis is missing.
std::optional<Curve> sled_curve(const sim::Recording& rec, const std::string& prefix, const std::array<double, 3>& d_S) {
  static const char* const kAxes[] = {"x", "y", "z"};
  const bool along_x = d_S[0] == 1.0 && d_S[1] == 0.0 && d_S[2] == 0.0;
  Curve c{along_x ? prefix + ".x" : prefix + " · u", "", rec.time, std::vector<double>(rec.time.size(), 0.0)};
  for (int k = 0; k < 3; ++k) {
    if (d_S[k] == 0.0) continue;
    const sim::Channel* ch = rec.find(prefix + "." + kAxes[k]);
    if (!ch || ch->values.size() != rec.time.size()) return std::nullopt;
    c.unit = ch->unit;
    for (size_t i = 0; i < c.values.size(); ++i) c.values[i] += d_S[k] * ch->values[i];
  }
  return c;
}

// "u = (0.500, 0, −0.866)".
std::string direction_text(const std::array<double, 3>& d) {
  const auto c = [](double v) { return v == 0.0 ? std::string("0") : format_fixed(v, 3); };
  return "u = (" + c(d[0]) + ", " + c(d[1]) + ", " + c(d[2]) + ")";
}

}  // namespace

std::vector<Figure> pulse_figures(const std::vector<const sim::Recording*>& runs, const std::vector<std::string>& labels,
                                  sim::UnitSystem units, const std::optional<MinimumPulse>& minimum) {
  const std::array<double, 3> d_S = minimum ? minimum->direction_S : std::array<double, 3>{1.0, 0.0, 0.0};
  const bool along_x = d_S[0] == 1.0 && d_S[1] == 0.0 && d_S[2] == 0.0;
  // Along a standard's impact direction u (sled axes) the title names u; along x, the channel.
  const std::string u = along_x ? "" : " along " + direction_text(d_S);
  const std::string accel_name = along_x ? std::string(channels::kSledAccelX) : "sled.accel · u";
  const std::string velocity_name = along_x ? std::string(channels::kSledVelocityX) : "sled.velocity · u";
  const std::string along = along_x ? "" : " along the impact direction u (sled axes)";
  PlotSpec accel{"Sled acceleration" + u + " (" + accel_name + ")", "Time [ms]",
                 axis_label("acceleration", "m/s^2", units), {}, true};
  PlotSpec velocity{"Sled velocity" + u + " (" + velocity_name + ")", "Time [ms]",
                    axis_label("velocity", "m/s", units), {}, true};
  if (minimum) {
    const DisplayUnit g = display_unit("m/s^2", units);
    const double ms = time_display_unit().scale;
    Series tri;
    tri.label = minimum->label;
    if (minimum->velocity_change > 0.0) tri.label += " (Δv ≥ " + display_value(minimum->velocity_change, "m/s", units, 3) + ")";
    tri.color = {0.45, 0.45, 0.45};
    tri.filled = true;
    tri.role = SeriesRole::Reference;
    tri.x = {minimum->t_start * ms, (minimum->t_start + minimum->rise_time) * ms, (minimum->t_start + minimum->duration) * ms};
    tri.y = {0.0, minimum->peak * g.scale, 0.0};
    accel.series.push_back(tri);
  }
  for (size_t r = 0; r < runs.size(); ++r) {
    const Dash dash = r == 0 ? Dash::Solid : Dash::Dashed;
    const std::string prefix = runs.size() > 1 ? labels[r] + ": " : "";
    if (const std::optional<Curve> a = sled_curve(*runs[r], "sled.accel", d_S))
      accel.series.push_back(to_series(*a, units, palette(r), dash, prefix + "sled acceleration"));
    if (const std::optional<Curve> v = sled_curve(*runs[r], "sled.velocity", d_S))
      velocity.series.push_back(to_series(*v, units, palette(r), dash, prefix + "sled velocity"));
  }
  std::vector<Figure> figures;
  const bool has_accel = std::any_of(accel.series.begin(), accel.series.end(), [](const Series& s) { return !s.filled; });
  if (has_accel || minimum)
    figures.push_back({"pulse_accel", "Crash pulse: sled acceleration" + along +
                                          std::string(minimum ? ", with the standard's minimum pulse behind it" : ""), accel});
  if (!velocity.series.empty()) figures.push_back({"pulse_velocity", "Crash pulse: sled velocity" + along, velocity});
  return figures;
}

std::string seat_description(const sim::Recording& rec) {
  // Recordings written before the scene named its seat: the subtitle (the seat's name or the deck's description).
  std::string seat = !rec.scene.seat.empty() ? rec.scene.seat : rec.scene.subtitle.empty() ? "(not named)" : rec.scene.subtitle;
  if (!rec.snapshots.empty() && !rec.snapshots.front().beams.empty()) {
    const auto& beams = rec.snapshots.front().beams;
    const long absorbers = std::count_if(beams.begin(), beams.end(), [](const sim::SnapBeam& b) { return b.is_absorber; });
    seat += "; " + std::to_string(beams.size()) + " beam elements";
    if (absorbers) seat += " (" + std::to_string(absorbers) + " energy absorbers)";
  }
  return seat;
}

}  // namespace report
