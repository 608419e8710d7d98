#include "sim/solver/multi_belt.h"

#include <algorithm>

#include "sim/fe/coupling.h"
#include "sim/solver/dynamics.h"

namespace sim::solver {

using Eigen::Vector3d;

Vector3d multi_belt_point_W(const Model& m, const State& s, size_t k, size_t i) {
  const MultiBeltPoint& p = m.multi_belts[k].path[i];
  if (p.ellipsoid >= 0) {
    const mb::Transform& X_WB = s.data.X_WB[m.ellipsoids[p.ellipsoid].body];
    return X_WB.R() * s.multi_belt_p_B[k][i] + X_WB.p();
  }
  if (p.node >= 0) return attachment_pose(s, {}).point_W(fe::point_on_node(m.seat->fe, *s.seat, p.node, p.arm));
  return attachment_pose(s, p.attached).point_W(p.p_FA);
}

namespace {

std::vector<restraint::SegmentEnds> multi_belt_ends(const Model& m, const State& s, size_t k) {
  std::vector<restraint::SegmentEnds> ends(m.multi_belts[k].path.size() - 1);
  for (size_t i = 0; i < ends.size(); ++i) ends[i] = {multi_belt_point_W(m, s, k, i), multi_belt_point_W(m, s, k, i + 1)};
  return ends;
}

// The body points of multi belt k where the webbing crosses each body of its path, at the
// current pose: the point of the contact ellipsoid on the ray from its centre toward the nearest
// point of the straight line between the path neighbours (facing the webbing), held in the body.
void place_multi_belt_body_points(const Model& m, State& s, size_t k) {
  const std::vector<MultiBeltPoint>& path = m.multi_belts[k].path;
  s.multi_belt_p_B[k].assign(path.size(), Vector3d::Zero());
  auto neighbour_W = [&](size_t i) {  // an anchor, or a neighbouring body's ellipsoid centre
    return path[i].ellipsoid >= 0 ? s.ellipsoid_W[path[i].ellipsoid].p_WE : multi_belt_point_W(m, s, k, i);
  };
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    if (path[i].ellipsoid < 0) continue;  // an anchor (a D-ring)
    const contact::Ellipsoid& e = s.ellipsoid_W[path[i].ellipsoid];
    const Vector3d a = neighbour_W(i - 1), b = neighbour_W(i + 1), ab = b - a;
    const double t = ab.squaredNorm() > 0.0 ? std::clamp((e.p_WE - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    Vector3d d = a + t * ab - e.p_WE;
    if (d.norm() < 1e-9) d = s.sled.R_WS * Vector3d::UnitX();  // the line through the centre: the front
    const Vector3d u = e.R_WE.transpose() * d.normalized();   // in ellipsoid axes
    const Vector3d p_W = e.p_WE + e.R_WE * (u / u.cwiseQuotient(e.semi_axes).norm());
    const mb::Transform& X_WB = s.data.X_WB[m.ellipsoids[path[i].ellipsoid].body];
    s.multi_belt_p_B[k][i] = X_WB.R().transpose() * (p_W - X_WB.p());
  }
}

}  // namespace

std::vector<Vector3d> multi_belt_path_W(const Model& m, const State& s, size_t k) {
  std::vector<Vector3d> path;
  for (size_t i = 0; i < m.multi_belts[k].path.size(); ++i) path.push_back(multi_belt_point_W(m, s, k, i));
  return path;
}

void fit_multi_belts(const Model& m, State& s) {
  s.multi_belt.clear();
  s.multi_belt_p_B.resize(m.multi_belts.size());
  for (size_t k = 0; k < m.multi_belts.size(); ++k) {
    place_multi_belt_body_points(m, s, k);
    s.multi_belt.push_back(m.multi_belts[k].belt.initial_state(multi_belt_ends(m, s, k), s.sled.t));
  }
}

void evaluate_multi_belt(const Model& m, State& s, size_t k) {
  s.multi_belt_result[k] =
      m.multi_belts[k].belt.evaluate(s.multi_belt[k], multi_belt_ends(m, s, k), s.sled.t, s.sled.a_WSo_W.norm());
}

}  // namespace sim::solver
