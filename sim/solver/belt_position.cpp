#include "sim/solver/belt_position.h"

#include <cmath>
#include <vector>

namespace sim::solver {
namespace {

// Nodes of a world polyline in body b's frame.
std::vector<Eigen::Vector3d> in_body(const State& s, int b, const std::vector<Eigen::Vector3d>& nodes_W) {
  const mb::Transform& X_WB = s.data.X_WB[b];
  std::vector<Eigen::Vector3d> out;
  out.reserve(nodes_W.size());
  for (const Eigen::Vector3d& p : nodes_W) out.push_back(X_WB.R().transpose() * (p - X_WB.p()));
  return out;
}

// The modelled crossing, m along the zone's landmark line.
double crossing(const State& s, const BeltZoneModel& z, const std::vector<Eigen::Vector3d>& nodes_W) {
  return restraint::zone_crossing(in_body(s, z.body, nodes_W), z.zone_B).along;
}

// The margin of a belt worn at fit_along when its crossing was `at_fit`, now that it is at `now`.
double slid_margin(const BeltZoneModel& z, double at_fit, double now) {
  const double along = z.fit_along + (now - at_fit);
  return std::min(along, (z.zone_B.p_high - z.zone_B.p_low).norm() - along);
}

// The side of strap j: the restraint lists the left strap first.
int strap_side(const BeltModel& b, int strap) { return b.straps.at(strap) == "shoulder_right" ? 1 : 0; }

}  // namespace

const BeltZoneModel* lap_zone(const Model& m, int belt) {
  const std::optional<BeltZoneModel>& z = m.occupants[m.belts[belt].occupant].pelvis_zone;
  return z ? &*z : nullptr;
}

const BeltZoneModel* strap_zone(const Model& m, int belt, int strap) {
  const BeltModel& b = m.belts[belt];
  const std::optional<BeltZoneModel>& z = m.occupants[b.occupant].shoulder_zone[strap_side(b, strap)];
  return z ? &*z : nullptr;
}

void fit_belt_positions(const Model& m, State& s) {
  s.belt_fit.assign(m.belts.size(), BeltFit{});
  for (size_t k = 0; k < m.belts.size(); ++k) {
    const int belt = static_cast<int>(k);
    if (const BeltZoneModel* z = lap_zone(m, belt)) s.belt_fit[k].lap = crossing(s, *z, s.belt[k].lap.path.nodes_W);
    for (size_t j = 0; j < s.belt[k].shoulders.size(); ++j)
      if (const BeltZoneModel* z = strap_zone(m, belt, static_cast<int>(j)))
        s.belt_fit[k].straps[j] = crossing(s, *z, s.belt[k].shoulders[j].path.nodes_W);
  }
}

double lap_pelvis_margin(const Model& m, const State& s, int belt) {
  const BeltZoneModel& z = *lap_zone(m, belt);
  return slid_margin(z, s.belt_fit[belt].lap, crossing(s, z, s.belt[belt].lap.path.nodes_W));
}

double strap_shoulder_margin(const Model& m, const State& s, int belt, int strap) {
  const BeltZoneModel& z = *strap_zone(m, belt, strap);
  return slid_margin(z, s.belt_fit[belt].straps.at(strap), crossing(s, z, s.belt[belt].shoulders.at(strap).path.nodes_W));
}

double lap_pelvis_angle(const Model& m, const State& s, int belt) {
  const BeltModel& b = m.belts[belt];
  const OccupantModel& occ = m.occupants[b.occupant];
  const int body = occ.pelvis_zone ? occ.pelvis_zone->body : m.ellipsoids[b.lower_torso].body;
  std::vector<Eigen::Vector3d> nodes_G = in_body(s, body, s.belt[belt].lap.path.nodes_W);
  const Eigen::Matrix3d R_GB = occ.R_BG[body - occ.first_body].transpose();
  for (Eigen::Vector3d& p : nodes_G) p = R_GB * p;  // directions only: the origin does not matter
  return restraint::lap_belt_pelvis_angle(nodes_G);
}

}  // namespace sim::solver
