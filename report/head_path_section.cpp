#include "report/head_path_section.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "report/build_common.h"
#include "report/display_units.h"
#include "sim/core/units.h"

namespace report {
namespace {

using Eigen::Vector3d;

const Rgb kSeatInitial{0.35, 0.35, 0.35};
const Rgb kSeatFinal{0.65, 0.65, 0.65};

Vector3d in_sled(const sim::Snapshot& s, const Vector3d& p_W) { return s.R_WS.transpose() * (p_W - s.p_WS); }

// The seat-in-front faces of a snapshot as closed outlines in the side view (x, z of S).
void add_seat_outline(const sim::Snapshot& s, double scale, const Rgb& color, Dash dash, const std::string& label,
                      PathSpec& path) {
  bool first = true;
  for (const sim::SnapSurface& f : s.surfaces) {
    if (f.kind != sim::SurfaceKind::SeatInFront) continue;
    Series line{first ? label : "", {}, {}, color, dash, 1.6};
    for (int k = 0; k <= 4; ++k) {
      const Vector3d p = in_sled(s, f.corners_W[k % 4]);
      line.x.push_back(p.x() * scale);
      line.y.push_back(p.z() * scale);
    }
    path.lines.push_back(std::move(line));
    first = false;
  }
}

// The outline of an ellipsoid seen along y of S: the shadow of {x : (x − c)ᵀ M⁻¹ (x − c) ≤ 1},
// M = R D² Rᵀ, on the x-z plane is the ellipse whose matrix is M's x-z block; its boundary is
// c + L (cos θ, sin θ) with L Lᵀ that block.
Series ellipse_outline(const sim::Snapshot& s, const sim::SnapEllipsoid& e, double scale) {
  const Eigen::Matrix3d R_SE = s.R_WS.transpose() * e.R_WE;
  const Eigen::Matrix3d M = R_SE * e.semi_axes.cwiseProduct(e.semi_axes).asDiagonal() * R_SE.transpose();
  Eigen::Matrix2d M_xz;
  M_xz << M(0, 0), M(0, 2), M(2, 0), M(2, 2);
  const Eigen::Matrix2d L = M_xz.llt().matrixL();
  const Vector3d c = in_sled(s, e.p_WE);
  Series out{"", {}, {}, palette(0), Dash::Solid, 0.5};
  for (int k = 0; k <= 48; ++k) {
    const double th = 2.0 * sim::kPi * k / 48.0;
    const Eigen::Vector2d p = Eigen::Vector2d(c.x(), c.z()) + L * Eigen::Vector2d(std::cos(th), std::sin(th));
    out.x.push_back(p.x() * scale);
    out.y.push_back(p.y() * scale);
  }
  return out;
}

bool has_seat_in_front(const sim::Recording& rec) {
  if (rec.snapshots.empty()) return false;
  for (const sim::SnapSurface& f : rec.snapshots.front().surfaces)
    if (f.kind == sim::SurfaceKind::SeatInFront) return true;
  return false;
}

// The first contact of the occupant's head ellipsoid with a surface (SOM-TA impact prediction),
// or null. Contact names of several bodies read "<contact>:<occupant>.<ellipsoid>/<surface>".
const sim::RunFacts::Impact* first_head_contact(const sim::Recording& rec, const std::string& occupant) {
  const std::string key = ":" + occupant + ".head/";
  for (const sim::RunFacts::Impact& i : rec.facts.impacts)  // in time order
    if (i.contact.find(key) != std::string::npos) return &i;
  return nullptr;
}

// The head path figure of occupant o, or none without head position channels.
std::optional<Figure> head_path_figure(const sim::Recording& rec, size_t o, sim::UnitSystem units) {
  const std::string occ = rec.scene.occupants[o].name;
  const sim::Channel* px = rec.find(occ + ".head.position.x");
  const sim::Channel* pz = rec.find(occ + ".head.position.z");
  if (!px || !pz) return std::nullopt;
  const DisplayUnit len = display_unit("m", units);
  PathSpec path;
  path.title = "Head path of " + occ + " over the seat in front (sled frame, side view)";
  path.x_label = "x (forward) [" + len.label + "]";
  path.y_label = "z (up) [" + len.label + "]";
  add_seat_outline(rec.snapshots.front(), len.scale, kSeatInitial, Dash::Solid, "seat in front, t = 0", path);
  bool outlines = false;
  for (const sim::Snapshot& s : rec.snapshots)
    for (const sim::SnapEllipsoid& e : s.ellipsoids)
      if (static_cast<size_t>(e.occupant) == o && e.name == "head") {
        path.lines.push_back(ellipse_outline(s, e, len.scale));
        if (!outlines) path.lines.back().label = "head ellipsoid, every " + ms(rec.snapshots.size() > 1 ? rec.snapshots[1].time - rec.snapshots[0].time : 0.0);
        outlines = true;
      }
  if (rec.snapshots.size() > 1)
    add_seat_outline(rec.snapshots.back(), len.scale, kSeatFinal, Dash::Dashed,
                     "seat in front, t = " + ms(rec.snapshots.back().time), path);
  Series cg{"head CG path", {}, {}, palette(5), Dash::Solid, 1.8};
  for (size_t k = 0; k < px->values.size(); ++k) {
    cg.x.push_back(px->values[k] * len.scale);
    cg.y.push_back(pz->values[k] * len.scale);
  }
  path.lines.push_back(std::move(cg));
  if (const sim::RunFacts::Impact* hit = first_head_contact(rec, occ)) {
    // A cross at the head CG at the first contact (linear between the channel samples).
    size_t k = 1;
    while (k + 1 < rec.time.size() && rec.time[k] < hit->time) ++k;
    const double f = rec.time[k] > rec.time[k - 1] ? (hit->time - rec.time[k - 1]) / (rec.time[k] - rec.time[k - 1]) : 0.0;
    const double x = (px->values[k - 1] + f * (px->values[k] - px->values[k - 1])) * len.scale;
    const double z = (pz->values[k - 1] + f * (pz->values[k] - pz->values[k - 1])) * len.scale;
    const double d = 0.012 * len.scale;  // 12 mm arms
    const std::string surface = hit->contact.substr(hit->contact.rfind('/') + 1);
    path.lines.push_back({"first head contact, " + surface + ", t = " + ms(hit->time), {x - d, x + d, NAN, x - d, x + d},
                          {z - d, z + d, NAN, z + d, z - d}, palette(1), Dash::Solid, 1.6});
  }
  Figure f{"head_path_" + occ,
           "Head path of " + occ + ": the head mass centre's path (channels " + occ + ".head.position.x, z) and the head "
           "ellipsoid's outline at every snapshot, in the sled frame seen from the side, over the seat in front at "
           "t = 0 and at the end (grey dashed; it differs when the back breaks over)", path};
  f.height = 330.0;
  return f;
}

}  // namespace

Section head_path_section(const sim::Recording& rec, sim::UnitSystem units) {
  Section s{"head_path", "Head path and the seat in front", {}, true};
  if (!has_seat_in_front(rec)) return Section{};
  for (size_t o = 0; o < rec.scene.occupants.size(); ++o)
    if (std::optional<Figure> f = head_path_figure(rec, o, units)) s.blocks.push_back(std::move(*f));
  if (s.blocks.empty()) return Section{};
  return s;
}

}  // namespace report
