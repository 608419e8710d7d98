#include "sim/restraint/belt_zone.h"

#include <cmath>
#include <limits>
#include <optional>

namespace sim::restraint {

namespace {

// The crossing of the polyline with the section plane furthest along `prefer`; none when the
// path stays on one side of it (or in it).
std::optional<Eigen::Vector3d> plane_crossing(std::span<const Eigen::Vector3d> nodes, const Eigen::Vector3d& o,
                                              const BeltZone& z) {
  std::optional<Eigen::Vector3d> best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double d0 = (nodes[i] - o).dot(z.n), d1 = (nodes[i + 1] - o).dot(z.n);
    if ((d0 < 0.0) == (d1 < 0.0)) continue;  // both on one side (a node in the plane counts as the + side)
    const Eigen::Vector3d p = nodes[i] + d0 / (d0 - d1) * (nodes[i + 1] - nodes[i]);
    const double score = (p - o).dot(z.prefer);
    if (score > best_score) best = p, best_score = score;
  }
  return best;
}

Eigen::Vector3d furthest_node(std::span<const Eigen::Vector3d> nodes, const Eigen::Vector3d& o, const Eigen::Vector3d& u) {
  Eigen::Vector3d best = nodes.front();
  for (const Eigen::Vector3d& p : nodes)
    if ((p - o).dot(u) > (best - o).dot(u)) best = p;
  return best;
}

}  // namespace

ZoneCrossing zone_crossing(std::span<const Eigen::Vector3d> nodes, const BeltZone& zone) {
  ZoneCrossing out;
  if (nodes.empty()) {
    out.margin = -std::numeric_limits<double>::infinity();
    return out;
  }
  const Eigen::Vector3d mid = 0.5 * (zone.p_low + zone.p_high);
  out.p = plane_crossing(nodes, mid, zone).value_or(furthest_node(nodes, mid, zone.prefer));
  const Eigen::Vector3d span = zone.p_high - zone.p_low;
  const double length = span.norm();
  out.along = (out.p - zone.p_low).dot(span / length);
  out.margin = std::min(out.along, length - out.along);
  return out;
}

BeltZone mirrored_in_y(BeltZone z) {
  const Eigen::Vector3d flip(1.0, -1.0, 1.0);
  z.p_low = z.p_low.cwiseProduct(flip);
  z.p_high = z.p_high.cwiseProduct(flip);
  z.n = z.n.cwiseProduct(flip);
  z.prefer = z.prefer.cwiseProduct(flip);
  return z;
}

double lap_belt_pelvis_angle(std::span<const Eigen::Vector3d> nodes_P) {
  if (nodes_P.size() < 2) return 0.0;
  const size_t n = nodes_P.size();
  const Eigen::Vector3d u = (nodes_P[0] - nodes_P[1]).normalized() + (nodes_P[n - 1] - nodes_P[n - 2]).normalized();
  return std::atan2(-u.z(), -u.x());
}

}  // namespace sim::restraint
