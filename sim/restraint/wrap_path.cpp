#include "sim/restraint/wrap_path.h"

#include "sim/restraint/planar_wrap.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sim::restraint {

void WrapPathOptions::validate() const {
  if (nodes < 3) throw std::invalid_argument("WrapPathOptions: nodes must be >= 3, got " + std::to_string(nodes));
  if (max_sweeps < 1) throw std::invalid_argument("WrapPathOptions: max_sweeps must be >= 1");
  if (!(tolerance > 0.0)) throw std::invalid_argument("WrapPathOptions: tolerance must be > 0");
  if (!(relaxation >= 0.0 && relaxation < 2.0))
    throw std::invalid_argument("WrapPathOptions: relaxation must be in (0, 2), got " + std::to_string(relaxation));
}

double polyline_length(std::span<const Eigen::Vector3d> nodes) {
  double l = 0.0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) l += (nodes[i + 1] - nodes[i]).norm();
  return l;
}

Eigen::Vector3d polyline_point_at(std::span<const Eigen::Vector3d> nodes, double s) {
  if (s <= 0.0) return nodes.front();
  for (size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double seg = (nodes[i + 1] - nodes[i]).norm();
    if (s <= seg && seg > 0.0) return nodes[i] + (s / seg) * (nodes[i + 1] - nodes[i]);
    s -= seg;
  }
  return nodes.back();
}

namespace {

// The plane a path is held in (section_plane), or none (n = 0).
struct Section {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  bool active() const { return n.squaredNorm() > 0.0; }
  void project(Eigen::Vector3d& x) const {
    if (active()) x -= n.dot(x - p) * n;
  }
};

// The point of the surface on the wrap side, scaled from the centre by `lift` (a seed starts just
// outside; the section plane passes through the surface point itself, so that a held side whose
// point lies in the plane gives back the same plane).
Eigen::Vector3d guide_point(const WrapObstacle& o, double lift) {
  const Eigen::Vector3d dir_E = o.wrap_side_E.normalized();
  const Eigen::Vector3d surf_E = dir_E / dir_E.cwiseQuotient(o.ellipsoid.semi_axes).norm();
  return o.ellipsoid.p_WE + o.ellipsoid.R_WE * (surf_E * lift);
}

// Moves p outside every obstacle (closest surface point of the one it is inside; in a section
// plane, alternating projections onto plane and surface, which converge to the section curve);
// returns the obstacle it now lies on, or −1.
int push_outside(Eigen::Vector3d& p, std::span<const WrapObstacle> obstacles, const Section& plane) {
  int on = -1;
  plane.project(p);
  for (int pass = 0; pass < 2; ++pass)
    for (size_t k = 0; k < obstacles.size(); ++k) {
      const auto& e = obstacles[k].ellipsoid;
      if (e.implicit(p) >= 0.0) continue;
      on = static_cast<int>(k);
      for (int it = 0; it < 60; ++it) {
        p = contact::closest_surface_point(e, p).p_W;
        if (!plane.active()) break;
        const double off = plane.n.dot(p - plane.p);
        plane.project(p);
        if (std::abs(off) < 1e-13 && e.implicit(p) >= -1e-12) break;
        if (e.implicit(p) >= 0.0) break;
      }
    }
  return on;
}

// First path: nodes spread by arc length along start → guide points → end.
void seed(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::span<const WrapObstacle> obstacles, int n,
          std::vector<Eigen::Vector3d>& nodes) {
  std::vector<Eigen::Vector3d> guide{a};
  for (const WrapObstacle& o : obstacles) guide.push_back(guide_point(o, 1.001));
  guide.push_back(b);
  const double total = polyline_length(guide);
  nodes.resize(n);
  for (int i = 0; i < n; ++i) nodes[i] = polyline_point_at(guide, total * i / (n - 1));
}

// The side the belt lies on after a solve, in W: from the first obstacle's centre to the middle
// node of its wrapped run, or to the closest point of a path that does not touch it. The guide
// point this side gives next time is that node itself, which lies in the section plane: held
// still, the plane does not move.
Eigen::Vector3d side_found(const WrapObstacle& o, const WrapPathState& state) {
  const auto& p = state.nodes_W;
  const Eigen::Vector3d& c = o.ellipsoid.p_WE;
  int first = -1, last = -1;
  for (size_t i = 0; i < p.size(); ++i)
    if (state.touching[i] == 0) {
      if (first < 0) first = static_cast<int>(i);
      last = static_cast<int>(i);
    }
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  if (first >= 0) {
    // A point on the surface: the ray through it meets the surface there.
    d = (state.arc_mid_W ? *state.arc_mid_W : p[(first + last) / 2]) - c;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const Eigen::Vector3d seg = p[i + 1] - p[i];
      const double s2 = seg.squaredNorm();
      const double s = s2 > 0.0 ? std::clamp((c - p[i]).dot(seg) / s2, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d q = p[i] + s * seg;
      if ((q - c).norm() < best) {
        best = (q - c).norm();
        d = q - c;
      }
    }
  }
  return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d(o.ellipsoid.R_WE * o.wrap_side_E.normalized());
}

// The path itself (solve_wrap_path without the held side).
double solve_path(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                  std::span<const WrapObstacle> obstacles, const WrapPathOptions& options, WrapPathState& state) {
  const int n = options.nodes;
  auto& p = state.nodes_W;
  const bool warm = static_cast<int>(p.size()) == n && state.R_WE_prev.size() == obstacles.size() &&
                    static_cast<int>(state.touching.size()) == n;
  if (!warm) {
    seed(start_W, end_W, obstacles, n, p);
    state.touching.assign(n, -1);
  } else {
    // Carry the previous path along: touching nodes with their obstacle, free nodes with the
    // anchors, blended linearly in node index.
    const Eigen::Vector3d da = start_W - p.front(), db = end_W - p.back();
    for (int i = 1; i < n - 1; ++i) {
      const int k = state.touching[i];
      if (k >= 0) {
        const auto& e = obstacles[k].ellipsoid;
        p[i] = e.p_WE + e.R_WE * (state.R_WE_prev[k].transpose() * (p[i] - state.p_WE_prev[k]));
      } else {
        const double s = static_cast<double>(i) / (n - 1);
        p[i] += (1.0 - s) * da + s * db;
      }
    }
  }
  state.R_WE_prev.resize(obstacles.size());
  state.p_WE_prev.resize(obstacles.size());
  for (size_t k = 0; k < obstacles.size(); ++k) {
    state.R_WE_prev[k] = obstacles[k].ellipsoid.R_WE;
    state.p_WE_prev[k] = obstacles[k].ellipsoid.p_WE;
  }
  p.front() = start_W;
  p.back() = end_W;
  Section plane;
  if (options.section_plane && !obstacles.empty()) {
    const Eigen::Vector3d nrm = (end_W - start_W).cross(guide_point(obstacles[0], 1.0) - start_W);
    if (nrm.norm() > 1e-12 * (end_W - start_W).squaredNorm()) plane = {start_W, nrm.normalized()};
  }
  if (plane.active() && obstacles.size() == 1) {
    // One obstacle in a section plane: the taut path in closed form (planar_wrap.h).
    // Into the state's own vectors (their storage reused; untouched if the closed form fails).
    PlanarWrap w{std::move(p), std::move(state.touching), 0.0, state.arc_mid_W};
    const bool solved = planar_wrap(start_W, end_W, obstacles[0], plane.n, n, w);
    p = std::move(w.nodes_W);
    state.touching = std::move(w.touching);
    if (solved) {
      state.arc_mid_W = w.arc_mid_W;
      state.converged = true;
      state.sweeps = 0;
      return w.length;
    }
  }
  state.arc_mid_W.reset();
  state.touching.assign(n, -1);
  for (int i = 1; i < n - 1; ++i) push_outside(p[i], obstacles, plane);
  const double w = options.relaxation > 0.0 ? options.relaxation : 2.0 / (1.0 + std::sin(3.14159265358979323846 / (n - 1)));
  state.converged = false;
  int sweep = 0;
  for (; sweep < options.max_sweeps; ++sweep) {
    double moved = 0.0;
    for (int i = 1; i < n - 1; ++i) {
      Eigen::Vector3d q = p[i] + w * (0.5 * (p[i - 1] + p[i + 1]) - p[i]);
      state.touching[i] = push_outside(q, obstacles, plane);
      moved = std::max(moved, (q - p[i]).norm());
      p[i] = q;
    }
    if (moved <= options.tolerance) {
      state.converged = true;
      ++sweep;
      break;
    }
  }
  state.sweeps = sweep;
  // A node that ended exactly on a surface without being pushed this sweep is still in contact.
  for (int i = 1; i < n - 1; ++i)
    if (state.touching[i] < 0)
      for (size_t k = 0; k < obstacles.size(); ++k)
        if (std::abs(contact::closest_surface_point(obstacles[k].ellipsoid, p[i]).signed_distance) <= 10.0 * options.tolerance)
          state.touching[i] = static_cast<int>(k);
  return polyline_length(p);
}

}  // namespace

double solve_wrap_path(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                       std::span<const WrapObstacle> obstacles, const WrapPathOptions& options, WrapPathState& state) {
  if (!options.section_plane || obstacles.empty()) return solve_path(start_W, end_W, obstacles, options, state);
  // The held side replaces the first obstacle's body-fixed side (WrapPathState::side_W).
  std::vector<WrapObstacle> held(obstacles.begin(), obstacles.end());
  if (state.side_W.squaredNorm() > 0.0) held[0].wrap_side_E = held[0].ellipsoid.R_WE.transpose() * state.side_W;
  const double length = solve_path(start_W, end_W, held, options, state);
  state.side_found_W = side_found(held[0], state);
  return length;
}

}  // namespace sim::restraint
