#include "render/gltf_tracks.h"

#include <algorithm>

namespace render {

namespace {

// A rotation matrix's quaternion, normalised in double (a recorded R is orthonormal only to
// its rounding, and glTF requires unit rotations).
Eigen::Quaterniond unit_quaternion(const Eigen::Matrix3d& R) { return Eigen::Quaterniond(R).normalized(); }

void append(std::vector<float>& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(v[i]));
}

}  // namespace

std::vector<size_t> key_frames(const sim::Recording& rec) {
  std::vector<size_t> out;
  for (size_t i = 0; i < rec.snapshots.size(); ++i)
    if (out.empty() || rec.snapshots[i].time > rec.snapshots[out.back()].time) out.push_back(i);
  return out;
}

bool same_part(const sim::SnapEllipsoid& a, const sim::SnapEllipsoid& b) {
  return a.occupant == b.occupant && a.body == b.body && a.name == b.name;
}
bool same_part(const sim::SnapSurface& a, const sim::SnapSurface& b) { return a.name == b.name; }
bool same_part(const sim::SnapMesh& a, const sim::SnapMesh& b) { return a.mesh == b.mesh; }
bool same_part(const sim::SnapBeam& a, const sim::SnapBeam& b) { return a.element == b.element; }
bool same_part(const sim::SnapBelt& a, const sim::SnapBelt& b) { return a.name == b.name; }
bool same_part(const sim::SnapAirbag& a, const sim::SnapAirbag& b) { return a.name == b.name; }

Pose ellipsoid_pose(const sim::SnapEllipsoid& e) { return {e.p_WE, unit_quaternion(e.R_WE), e.semi_axes}; }

Pose airbag_pose(const sim::SnapAirbag& a) { return {a.p_WO, unit_quaternion(a.R_WB), a.scale * a.semi_axes}; }

Pose mesh_pose(const sim::SnapMesh& m) { return {m.p_WM, unit_quaternion(m.R_WM), Eigen::Vector3d::Ones()}; }

Pose surface_pose(const sim::SnapSurface& s) {
  const Eigen::Vector3d e1 = s.corners_W[0] - s.corners_W[1];
  const Eigen::Vector3d normal = e1.cross(s.corners_W[2] - s.corners_W[1]);
  Pose p;
  p.t = s.corners_W[1];
  if (normal.norm() > 0.0) {  // a degenerate quad keeps the identity
    Eigen::Matrix3d R;
    R.col(0) = e1.normalized();
    R.col(2) = normal.normalized();
    R.col(1) = R.col(2).cross(R.col(0));
    p.q = unit_quaternion(R);
  }
  return p;
}

PoseKeys pose_keys(const std::vector<Pose>& poses) {
  PoseKeys keys;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (size_t k = 0; k < poses.size(); ++k) {
    Eigen::Quaterniond q = poses[k].q.normalized();
    if (k > 0 && q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // q and -q are one rotation
    previous = q;
    append(keys.t, poses[k].t);
    for (int i = 0; i < 4; ++i) keys.r.push_back(static_cast<float>(q.coeffs()[i]));  // x, y, z, w
    append(keys.s, poses[k].s);
  }
  return keys;
}

LineKeys line_keys(const KeyedPolylines& polylines) {
  LineKeys out;
  if (polylines.empty()) return out;
  const size_t n_lines = polylines.front().size();
  std::vector<size_t> points(n_lines, 0);
  for (const auto& key : polylines)
    for (size_t i = 0; i < n_lines; ++i) points[i] = std::max(points[i], key[i].size());
  // Key k's vertices: each polyline's points, its last repeated up to its count (a polyline a key
  // has no points for keeps the first key's).
  auto vertices = [&](size_t k) {
    std::vector<Eigen::Vector3d> v;
    for (size_t i = 0; i < n_lines; ++i) {
      const std::vector<Eigen::Vector3d>& line = polylines[k][i].empty() ? polylines[0][i] : polylines[k][i];
      for (size_t j = 0; j < points[i]; ++j) v.push_back(line[std::min(j, line.size() - 1)]);
    }
    return v;
  };
  const std::vector<Eigen::Vector3d> base = vertices(0);
  for (const Eigen::Vector3d& p : base) append(out.base, p);
  for (size_t k = 1; k < polylines.size(); ++k) {
    const std::vector<Eigen::Vector3d> at_k = vertices(k);
    std::vector<float>& target = out.targets.emplace_back();
    for (size_t v = 0; v < at_k.size(); ++v) append(target, at_k[v] - base[v]);
  }
  uint32_t first = 0;
  for (size_t i = 0; i < n_lines; ++i) {
    for (uint32_t j = 0; j + 1 < points[i]; ++j) out.indices.insert(out.indices.end(), {first + j, first + j + 1});
    first += static_cast<uint32_t>(points[i]);
  }
  return out;
}

std::vector<float> morph_weights(size_t keys) {
  const size_t targets = keys - 1;
  std::vector<float> w(keys * targets, 0.0f);
  for (size_t k = 1; k < keys; ++k) w[k * targets + (k - 1)] = 1.0f;
  return w;
}

}  // namespace render
