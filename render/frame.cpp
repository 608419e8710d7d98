#include "render/frame.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "render/palette.h"
#include "sim/core/display_text.h"

namespace render {

namespace {

struct TracedBody {
  const char* label;
  std::array<const char*, 5> names;  // accepted segment names, first match wins
  Rgba colour;
};

// Head, chest and pelvis under the names the occupant models use.
const std::array<TracedBody, 3> kTraced{{
    {"HEAD", {"head", "", "", "", ""}, {200, 40, 40, 255}},
    {"CHEST", {"upper_torso", "thorax", "chest", "upper_trunk", "torso"}, {30, 140, 60, 255}},
    {"PELVIS", {"pelvis", "lower_torso", "", "", ""}, {40, 70, 200, 255}},
}};

const sim::SnapBody* find_body(const sim::Snapshot& snap, int occupant, const TracedBody& traced) {
  for (const char* name : traced.names) {
    if (!*name) break;
    for (const auto& b : snap.bodies)
      if (b.occupant == occupant && b.name == name) return &b;
  }
  return nullptr;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

int occupant_count(const sim::Recording& rec) {
  int n = static_cast<int>(rec.scene.occupants.size());
  for (const auto& snap : rec.snapshots)
    for (const auto& b : snap.bodies) n = std::max(n, b.occupant + 1);
  return n;
}

// Paths of the traced bodies up to `frame`, as the current camera sees them. A riding camera
// sees each earlier point where it was relative to the sled: p_S(t_k) carried by today's X_WS.
void add_traces(Overlay& o, const ViewPlan& plan, const sim::Recording& rec, size_t frame, const Camera& camera) {
  const sim::Snapshot& now = rec.snapshots[frame];
  const int occupants = occupant_count(rec);
  for (int occ = 0; occ < occupants; ++occ) {
    for (const auto& traced : kTraced) {
      Rgba colour = traced.colour;
      colour.a = 210;  // the occupant shows through a trace crossing it
      Polyline2D line{{}, colour, 1.6};
      for (size_t k = 0; k <= frame; ++k) {
        const sim::Snapshot& snap = rec.snapshots[k];
        const sim::SnapBody* b = find_body(snap, occ, traced);
        if (!b) continue;
        Eigen::Vector3d p_W = b->p_WBcm;
        if (plan.rig.ride_on_sled) p_W = now.R_WS * (snap.R_WS.transpose() * (p_W - snap.p_WS)) + now.p_WS;
        const Eigen::Vector3d px = camera.project(p_W);
        line.points.emplace_back(px.x(), px.y());
      }
      if (line.points.size() >= 2) o.lines.push_back(std::move(line));
    }
  }
}

// Fits `text` into `width` px, cutting it with "..." when it is longer, and to at most
// sim::kMaxShownTitleChars characters in any case (the last three then "..."). Cuts whole UTF-8
// characters (a continuation byte 10xxxxxx stays with the byte that leads it), so Cairo never
// sees a broken sequence ("§", "°", "≤" in titles). The longest prefix that fits is found by
// bisection on the number of characters: O(log n) measurements of at most the limit's length,
// where shortening a character at a time measured the whole text for each (quadratic).
std::string fit_text(const std::string& text, double width, double size_px, bool bold) {
  constexpr size_t kMax = sim::kMaxShownTitleChars;
  std::vector<size_t> starts;  // byte offset of each character, the first kMax + 1 of them
  for (size_t i = 0; i < text.size() && starts.size() <= kMax;) {
    starts.push_back(i);
    ++i;
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
  }
  const bool over_limit = starts.size() > kMax;
  if (!over_limit && text_width(text, size_px, bold, true) <= width) return text;
  auto prefix = [&](size_t chars) { return text.substr(0, chars < starts.size() ? starts[chars] : text.size()) + "..."; };
  // Largest k with prefix(k) fitting; k = 0 ("...") is taken when nothing else fits.
  size_t lo = 0, hi = over_limit ? kMax - 3 : starts.size() - 1;
  while (lo < hi) {
    const size_t mid = lo + (hi - lo + 1) / 2;
    if (text_width(prefix(mid), size_px, bold, true) <= width) lo = mid;
    else hi = mid - 1;
  }
  return prefix(lo);
}

// Top-left: program, title, subtitle. Top-right: view, time, and the path legend.
void add_title_block(Overlay& o, const sim::Recording& rec, size_t frame, const Camera& camera,
                     const std::string& version, bool traces) {
  const double f = text_scale(camera.width, camera.height);
  const double left = 14 * f, right = camera.width - 14 * f;
  const double line1 = 22 * f, line2 = 42 * f, line3 = 60 * f;
  const std::string time = time_label(rec.snapshots[frame].time);
  const std::string view = fit_text("VIEW: " + upper(camera.name), 0.5 * camera.width - 14 * f, 14 * f, true);
  const double right_block = std::max(text_width(view, 14 * f, true, true), text_width(time, 14 * f, true, true));
  const double room = right - left - right_block - 16 * f;
  o.texts.push_back({fit_text("SEATSIM " + version, room, 15 * f, true), left, line1, 15 * f, true, true, Align::Left, kInk});
  o.texts.push_back({view, right, line1, 14 * f, true, true, Align::Right, kInk});
  o.texts.push_back({time, right, line2, 14 * f, true, true, Align::Right, kInk});
  if (!rec.scene.title.empty())
    o.texts.push_back({fit_text(rec.scene.title, room, 14 * f, false), left, line2, 14 * f, false, true, Align::Left, kInk});
  double legend_x = right;  // the path legend, right-aligned on line 3
  if (traces) {
    for (auto it = kTraced.rbegin(); it != kTraced.rend(); ++it) {
      o.texts.push_back({it->label, legend_x, line3, 11 * f, true, true, Align::Right, it->colour});
      legend_x -= text_width(it->label, 11 * f, true, true) + 10 * f;
    }
    o.texts.push_back({"PATH:", legend_x, line3, 11 * f, false, true, Align::Right, kInk});
    legend_x -= text_width("PATH:", 11 * f, false, true) + 16 * f;
  }
  if (!rec.scene.subtitle.empty())
    o.texts.push_back({fit_text(rec.scene.subtitle, legend_x - left, 13 * f, false), left, line3, 13 * f, false, true,
                       Align::Left, kInk});
}

// Below the title block, in red: the elements broken by this frame's time, with when they broke.
void add_rupture_notice(Overlay& o, const sim::Recording& rec, size_t frame, const Camera& camera) {
  std::string text;
  int shown = 0, broken = 0;
  for (const sim::RuptureEvent& e : rec.structure.ruptures) {
    if (e.time > rec.snapshots[frame].time + 1e-12) continue;
    ++broken;
    if (shown++ < 3) {
      char at[32];
      std::snprintf(at, sizeof at, "%.1f MS", e.time * 1e3);
      text += std::string(text.empty() ? "" : ", ") + "EL " + std::to_string(e.element) + " AT " + at;
    }
  }
  if (broken == 0) return;
  if (broken > shown) text += ", +" + std::to_string(broken - shown) + " MORE";
  const double f = text_scale(camera.width, camera.height);
  o.texts.push_back({fit_text("BROKEN: " + text, camera.width - 28 * f, 12 * f, true), 14 * f, 80 * f, 12 * f, true, true,
                     Align::Left, kRuptureInk});
}

// Bottom-right: colour bars. Bottom-left: the grid's scale bar and label.
void add_legends(Overlay& o, const ViewPlan& plan, const Camera& camera, const EventScales& scales) {
  const double f = text_scale(camera.width, camera.height);
  const double y = camera.height - 30.0 * f, bar_w = 0.2 * camera.width;
  double x = camera.width - 14.0 * f - bar_w;
  auto bar = [&](const Legend& l) {
    const std::string title = fit_text(l.title + " [" + l.unit + "]", bar_w + 24 * f, 11 * f, true);
    o.bars.push_back({title, l.max_si / l.display_factor, x, y, bar_w, 10 * f, 11 * f});
    x -= bar_w + 30 * f;
  };
  if (scales.has_beams) bar(scales.beam);
  if (scales.has_belts) bar(scales.belt_force);
  if (!plan.spec.grid) return;
  const double px = plan.grid.spacing * camera.pixels_per_metre();
  if (!camera.perspective && px >= 8 && px <= 0.3 * camera.width)
    o.scale = ScaleBar{14 * f, camera.height - 30.0 * f, px, plan.grid.unit_label, 11 * f};
  o.texts.push_back({plan.grid.label + (camera.perspective ? " (PERSPECTIVE)" : ""), 14 * f, camera.height - 12.0 * f,
                     11 * f, false, true, Align::Left, kInk});
}

}  // namespace

double text_scale(int width, int height) {
  return std::clamp(std::min(width / 800.0, height / 600.0), 0.6, 2.0);
}

FrameMargins frame_margins(int width, int height) {
  const double f = text_scale(width, height);
  return {static_cast<int>(std::lround(84 * f)), static_cast<int>(std::lround(64 * f)), static_cast<int>(std::lround(24 * f))};
}

std::string time_label(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "TIME = %.4f SEC", t);
  return buf;
}

ViewPlan plan_view(const sim::ViewSpec& spec, const sim::Recording& rec) {
  ViewPlan plan;
  plan.spec = spec;
  const Aabb box_F = event_bounds(rec, spec.ride_on_sled);
  plan.rig = make_camera_rig(spec, box_F, frame_margins(spec.width, spec.height_px));
  plan.grid = make_grid(plan.rig.camera_F, box_F, rec.scene.deck_units);
  plan.fixed.camera_F = plan.rig.camera_F;
  if (spec.grid) {
    DrawList grid_F;
    add_grid(grid_F, plan.grid, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    plan.fixed.lines = std::move(grid_F.lines);
  }
  return plan;
}

Camera frame_camera(const ViewPlan& plan, const sim::Snapshot& snap) { return place_camera(plan.rig, snap.R_WS, snap.p_WS); }

DrawList frame_scene_list(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const EventScales& scales,
                          const SceneStyle& style) {
  const sim::Snapshot& snap = rec.snapshots.at(frame);
  SceneStyle s = style;
  s.force_arrows = style.force_arrows || plan.spec.force_arrows;
  const Camera camera = frame_camera(plan, snap);
  return build_draw_list(snap, rec.scene, scales, s, &camera);
}

DrawList frame_draw_list(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const EventScales& scales,
                         const SceneStyle& style) {
  DrawList list = frame_scene_list(plan, rec, frame, scales, style);
  const sim::Snapshot& snap = rec.snapshots.at(frame);
  if (plan.spec.grid) {
    if (plan.rig.ride_on_sled) add_grid(list, plan.grid, snap.R_WS, snap.p_WS);
    else add_grid(list, plan.grid, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  }
  return list;
}

Overlay frame_overlay(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const Camera& camera,
                      const EventScales& scales, const std::string& program_version) {
  Overlay o;
  // Paths need occupants (a seat-only run has none to trace).
  const bool traces = plan.spec.traces && !rec.scene.occupants.empty();
  if (traces) add_traces(o, plan, rec, frame, camera);
  add_title_block(o, rec, frame, camera, program_version, traces);
  add_rupture_notice(o, rec, frame, camera);
  add_legends(o, plan, camera, scales);
  return o;
}

}  // namespace render
