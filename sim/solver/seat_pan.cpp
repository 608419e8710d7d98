#include "sim/solver/seat_pan.h"

#include <array>

#include "sim/solver/state.h"

namespace sim::solver {
namespace {

using Eigen::Vector3d;

const char* kAxes[] = {"x", "y", "z"};

// The sampled positions of a pan as vectors, or empty when a channel is missing.
std::vector<Vector3d> positions(const Recording& rec, const std::string& occupant) {
  std::array<const Channel*, 3> c{};
  for (int i = 0; i < 3; ++i)
    if (!(c[i] = rec.find(occupant + ".seat_pan.position." + kAxes[i]))) return {};
  std::vector<Vector3d> out(rec.time.size());
  for (size_t k = 0; k < out.size(); ++k) out[k] = Vector3d(c[0]->values[k], c[1]->values[k], c[2]->values[k]);
  return out;
}

// First and second derivatives of r at sample k (uniform step h): central inside, second-order
// one-sided at the two ends. Written in the steps d = r[i+1] − r[i], so that a point that does
// not move (a rigid pan) has derivatives exactly zero, not round-off.
std::pair<Vector3d, Vector3d> derivatives(const std::vector<Vector3d>& r, size_t k, double h) {
  const size_t n = r.size();
  const auto d = [&](size_t i) -> Vector3d { return r[i + 1] - r[i]; };
  if (k == 0) return {(3.0 * d(0) - d(1)) / (2.0 * h), (-2.0 * d(0) + 3.0 * d(1) - d(2)) / (h * h)};
  if (k == n - 1)
    return {(3.0 * d(n - 2) - d(n - 3)) / (2.0 * h), (2.0 * d(n - 2) - 3.0 * d(n - 3) + d(n - 4)) / (h * h)};
  return {(d(k) + d(k - 1)) / (2.0 * h), (d(k) - d(k - 1)) / (h * h)};
}

}  // namespace

Eigen::Vector3d seat_pan_position_S(const Model& m, const State& s, const OccupantModel& o) {
  const SeatPanModel& pan = *o.seat_pan;
  if (pan.fe_node < 0) return pan.p_S;
  return m.seat->fe.node_p0_W[pan.fe_node] + s.seat->node_u_W[pan.fe_node];
}

void add_seat_pan_accelerations(const Model& m, Recording& rec) {
  if (rec.time.size() < 4) return;
  const double h = m.output.channel_interval;
  for (const OccupantModel& o : m.occupants) {
    if (!o.seat_pan) continue;
    const std::vector<Vector3d> r = positions(rec, o.name);
    if (r.empty()) continue;
    std::array<size_t, 3> out{};
    for (int i = 0; i < 3; ++i)
      out[i] = rec.add_channel(o.name + ".seat_pan.accel." + kAxes[i], "m/s^2", o.name + "_accel", "acceleration");
    for (size_t k = 0; k < r.size(); ++k) {
      const pulse::SledKinematics sled = m.pulse.at(rec.time[k]);
      const Vector3d& w = sled.w_WS_S;
      const auto [v_rel, a_rel] = derivatives(r, k, h);
      const Vector3d a =
          sled.a_WSo_S + sled.alpha_WS_S.cross(r[k]) + w.cross(w.cross(r[k])) + 2.0 * w.cross(v_rel) + a_rel;
      for (int i = 0; i < 3; ++i) rec.channels[out[i]].values.push_back(a[i]);
    }
  }
}

}  // namespace sim::solver
