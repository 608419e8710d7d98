// Pulse, solver, output and test data: how the run is driven and what it writes.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/deck/readers.h"
#include "sim/spec/run_limits.h"

namespace sim::deck {
namespace {

std::string seconds(double t) {
  std::ostringstream s;
  s << t << " s";
  return s.str();
}

std::string count_text(double n) {
  std::ostringstream s;
  if (n < 1e7) s << std::llround(n);
  else s << std::setprecision(3) << n;
  return s.str();
}

// A count that an interval sets (samples, snapshots) must stay within `limit`.
void check_count(const Value& interval, double count, double limit, const std::string& what, double t_end) {
  if (count <= limit) return;
  interval.fail(count_text(count) + " " + what + " over t_end = " + seconds(t_end) + ", more than the " +
                count_text(limit) + " seatsim records; lengthen the interval or shorten t_end");
}

}  // namespace

PulseSpec read_pulse(const Value& v) {
  PulseSpec p;
  const Value att = v["attitude"];
  p.yaw = att["yaw"].quantity();
  p.pitch = att["pitch"].quantity();
  p.roll = att["roll"].quantity();
  p.v0_S = v["initial_velocity"].vec3();
  p.attitude_rate0 = v["attitude_rate"].vec3();
  const bool tables = v["acceleration"].present(), standard = v["standard"].present();
  if (tables && standard) v.fail("give acceleration tables or a standard pulse, not both");
  if (tables) {
    for (const char* axis : {"x", "y", "z", "roll", "pitch", "yaw"})
      if (v["acceleration"][axis].present())
        p.acceleration.emplace(axis, v["acceleration"][axis].table(Table1D::Outside::Zero));
    if (p.acceleration.empty()) v["acceleration"].fail("no acceleration table given (x, y, z, roll, pitch, yaw)");
  }
  if (standard) {
    const Value s = v["standard"];
    p.standard = s["name"].choice();
    p.standard_peak = s["peak"].optional_quantity();
    p.standard_delta_v = s["delta_v"].optional_quantity();
    p.standard_yaw_right = s["yaw_right"].flag();
  }
  return p;
}

SolverSpec read_solver(const Value& v) {
  SolverSpec s;
  s.t_end = v["t_end"].quantity();
  s.integrator = v["integrator"].choice();
  s.dt = v["dt"].quantity();
  s.dt_min = v["dt_min"].quantity();
  s.dt_max = v["dt_max"].quantity();
  s.rtol = v["rtol"].number();
  s.atol = v["atol"].number();
  s.threads = static_cast<int>(v["threads"].integer());
  if (!(s.dt_min <= s.dt_max)) v["dt_min"].fail("expected dt_min <= dt_max, found dt_min > dt_max");
  if (!(s.dt < s.t_end)) v["dt"].fail("expected a step shorter than t_end");
  const bool fixed = s.integrator == "rk4" || s.integrator == "adams";
  const double steps = s.t_end / (fixed ? s.dt : s.dt_max);
  if (steps > kMaxSteps)
    v[fixed ? "dt" : "dt_max"].fail(count_text(steps) + " steps over t_end = " + seconds(s.t_end) + (fixed ? "" : " at least") +
                                    ", more than the " + count_text(kMaxSteps) + " seatsim takes in one run; " +
                                    "shorten t_end or lengthen the step");
  return s;
}

ViewSpec read_view(const Value& v) {
  ViewSpec view;
  view.name = v["name"].text();
  view.preset = v["preset"].choice();
  view.perspective = v["projection"].choice() == "perspective";
  view.ride_on_sled = v["ride_on_sled"].flag();
  view.fov_deg = v["fov"].quantity() / kDegree;
  view.height = v["visible_height"].optional_quantity();
  if (view.preset == "custom") {
    if (!v["eye"].present() || !v["target"].present()) v.fail("a custom view needs eye and target");
    view.eye = v["eye"].vec3();
    view.target = v["target"].vec3();
    if ((view.eye - view.target).norm() < 1e-9) v["eye"].fail("eye and target coincide");
  }
  view.up = v["up"].vec3();
  view.width = static_cast<int>(v["width"].integer());
  view.height_px = static_cast<int>(v["height"].integer());
  view.grid = v["grid"].flag();
  view.traces = v["traces"].flag();
  view.force_arrows = v["force_arrows"].flag();
  return view;
}

namespace {

// output.film_interval: at most t_end, and a whole number of channel intervals, so that every
// film frame is a channel sample's state (sim/solver/simulate.cpp) and the films neither move the
// solver's steps nor need poses interpolated between them.
double read_film_interval(const Value& v, double channel_interval, double t_end) {
  const double film = v.quantity();
  check_count(v, t_end / film, kMaxSnapshots, "film frames a view", t_end);
  if (film > t_end) v.fail("expected at most t_end (" + seconds(t_end) + "), found " + seconds(film));
  const double samples = film / channel_interval;
  if (samples < 1.0 - 1e-9 || std::abs(samples - std::round(samples)) > 1e-6 * samples)
    v.fail("expected a whole number of channel intervals (" + seconds(channel_interval) + "), found " + seconds(film));
  return film;
}

}  // namespace

OutputSpec read_output(const Value& v, double t_end) {
  OutputSpec o;
  o.print_interval = v["print_interval"].quantity();
  o.channel_interval = v["channel_interval"].quantity();
  check_count(v["channel_interval"], t_end / o.channel_interval, kMaxChannelSamples, "samples a channel", t_end);
  check_count(v["print_interval"], t_end / o.print_interval, kMaxSnapshots, "snapshots (frames a view)", t_end);
  if (o.print_interval > t_end)
    v["print_interval"].fail("expected at most t_end (" + seconds(t_end) + "), found " + seconds(o.print_interval));
  if (o.channel_interval > o.print_interval)
    v["channel_interval"].fail("expected at most the print interval (" + seconds(o.print_interval) + "), found " +
                               seconds(o.channel_interval));
  const std::vector<Value> views = v["views"].items();
  if (views.size() > kMaxViews)
    views[kMaxViews].fail("expected at most " + std::to_string(kMaxViews) + " views, found " + std::to_string(views.size()));
  for (const Value& view : views) {
    o.views.push_back(read_view(view));
    for (size_t i = 0; i + 1 < o.views.size(); ++i)
      if (o.views[i].name == o.views.back().name) view["name"].fail("duplicate view name '" + o.views.back().name + "'");
  }
  if (o.views.empty()) o.views.push_back(ViewSpec{});
  for (const Value& t : v["strip_times"].items()) {
    const double time = t.quantity();
    if (time < 0.0 || time > t_end)
      t.fail("expected a time in [0, t_end] = [0, " + seconds(t_end) + "], found " + seconds(time));
    o.strip_times.push_back(time);
  }
  if (o.strip_times.empty()) {
    // Six evenly spaced print times over the event, the first at t = 0.
    const long prints = std::lround(std::floor(t_end / o.print_interval + 1e-9));
    for (int i = 0; i < 6; ++i) o.strip_times.push_back(std::round(prints * i / 5.0) * o.print_interval);
  }
  o.frames = v["frames"].flag();
  o.animation = v["animation"].flag();
  o.animation_time_scale = v["animation_time_scale"].quantity();
  if (v["film_interval"].present()) o.film_interval = read_film_interval(v["film_interval"], o.channel_interval, t_end);
  o.report = v["report"].flag();
  return o;
}

TestDataSpec read_test_data(const Value& v) {
  TestDataSpec t;
  t.file = (v.file().parent_path() / v["file"].text()).lexically_normal();
  if (!std::filesystem::exists(t.file)) v["file"].fail("cannot find test data file '" + t.file.string() + "'");
  (void)v["file"].named_file(kMaxTestDataBytes);
  t.format = v["format"].present() ? v["format"].choice() : (t.file.extension() == ".mme" ? "iso-mme" : "csv");
  t.decimal = decimal_mark_from_name(v["decimal"].present() ? v["decimal"].choice() : "");
  t.channels = read_test_channels(v);
  return t;
}

namespace {

// A threshold: the deck's value, else the schema's default, else not judged.
std::optional<double> threshold(const Value& v, bool number = false) {
  if (!v.available()) return std::nullopt;
  return number ? v.number() : v.quantity();
}

ValidationThresholds read_validation(const Value& v) {
  ValidationThresholds t;
  t.min_rating = threshold(v["min_rating"], true);
  t.max_sg_magnitude = threshold(v["max_sprague_geers_magnitude"]);
  t.max_sg_phase = threshold(v["max_sprague_geers_phase"]);
  t.max_sg_combined = threshold(v["max_sprague_geers_combined"]);
  t.max_peak_difference = threshold(v["max_peak_difference"]);
  t.max_peak_time_difference = threshold(v["max_peak_time_difference"]);
  t.corridor = threshold(v["corridor"]);
  return t;
}

}  // namespace

std::vector<TestChannelMap> read_test_channels(const Value& v) {
  const ValidationThresholds thresholds = read_validation(v["validation"]);
  // "none" -> 0 (unfiltered), a class -> its number; absent: not named.
  const auto cfc_of = [](const Value& key) -> std::optional<int> {
    if (!key.present()) return std::nullopt;
    const std::string c = key.choice();
    return c == "none" ? 0 : std::stoi(c);
  };
  const std::optional<int> entry_cfc = cfc_of(v["cfc"]);
  std::vector<TestChannelMap> channels;
  for (const Value& c : v["channels"].items()) {
    channels.push_back({c["test"].text(), c["sim"].text(), c.path(), c["test"].where(), c["sim"].where(), thresholds,
                        c["cfc"].present() ? cfc_of(c["cfc"]) : entry_cfc, c["cross_plot"].flag()});
  }
  return channels;
}

}  // namespace sim::deck
