#include "sim/restraint/wrap_belt.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sim::restraint {

WrapBelt::WrapBelt(WrapBeltModel m) : m_(std::move(m)), webbing_(m_.webbing) {
  m_.path.validate();
  for (size_t k = 0; k < m_.friction_fraction.size(); ++k)
    if (!(m_.friction_fraction[k] >= 0.0 && m_.friction_fraction[k] < 1.0))
      throw std::invalid_argument("WrapBelt: friction_fraction[" + std::to_string(k) + "] must be in [0, 1), got " +
                                  std::to_string(m_.friction_fraction[k]));
}

WrapBelt::State WrapBelt::initial_state(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                                        std::span<const WrapObstacle> obstacles) const {
  if (!m_.friction_fraction.empty() && m_.friction_fraction.size() != obstacles.size())
    throw std::invalid_argument("WrapBelt: friction_fraction has " + std::to_string(m_.friction_fraction.size()) +
                                " entries for " + std::to_string(obstacles.size()) + " obstacles");
  State s;
  s.zero_load_length = solve_wrap_path(start_W, end_W, obstacles, m_.path, s.path);
  if (!(s.zero_load_length > 0.0)) throw std::invalid_argument("WrapBelt: the initial belt has zero length");
  return s;
}

WrapBeltOutput WrapBelt::evaluate(State& s, const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                                  std::span<const WrapObstacle> obstacles) const {
  WrapBeltOutput out;
  out.length = solve_wrap_path(start_W, end_W, obstacles, m_.path, s.path);
  out.strain = webbing_.strain(out.length, s.zero_load_length);
  out.tension = webbing_.force(s.webbing, out.strain);
  out.loads.assign(obstacles.size(), {});
  const auto& p = s.path.nodes_W;
  const auto& on = s.path.touching;
  const int n = static_cast<int>(p.size());
  const auto unit = [](const Eigen::Vector3d& v) {
    const double l = v.norm();
    return l > 0.0 ? Eigen::Vector3d(v / l) : Eigen::Vector3d::Zero();
  };
  // Walk from the start over the runs of nodes touching one obstacle. Each free span between two
  // runs (or a run and an anchor) is straight, so its direction is the chord between its end
  // nodes; using that chord at both ends makes the belt's forces balance exactly. The tension
  // drops by (1 − f_k) after each touched obstacle.
  double t = out.tension;
  int from = 0;  // last node of the previous run (or the start anchor)
  bool first = true;
  int i = 1;
  while (i < n - 1) {
    if (on[i] < 0) {
      ++i;
      continue;
    }
    const int k = on[i];
    int last = i;
    while (last + 1 < n - 1 && on[last + 1] == k) ++last;
    const Eigen::Vector3d u_in = unit(p[from] - p[i]);  // from the run toward where the belt comes from
    if (first) out.f_start_W = -t * u_in;
    first = false;
    if (from > 0) out.loads[on[from]].f_W += -t * u_in;  // the previous run's outgoing pull
    const double f = m_.friction_fraction.empty() ? 0.0 : m_.friction_fraction[k];
    ObstacleLoad& load = out.loads[k];
    load.f_W += t * u_in;
    load.touched = true;
    t *= 1.0 - f;
    from = last;
    i = last + 1;
  }
  const Eigen::Vector3d u_last = unit(p[n - 1] - p[from]);  // last free span, toward the end
  if (first) out.f_start_W = t * u_last;
  if (from > 0) out.loads[on[from]].f_W += t * u_last;
  out.end_tension = t;
  out.f_end_W = -t * u_last;
  for (size_t k = 0; k < obstacles.size(); ++k)
    if (out.loads[k].touched) out.loads[k].p_W = belt_point_of_action(obstacles[k].ellipsoid, out.loads[k].f_W);
  return out;
}

void WrapBelt::commit(State& s, const WrapBeltOutput& out) const {
  webbing_.commit(s.webbing, out.strain, s.zero_load_length);
  adopt_wrap_side(s.path);
}

}  // namespace sim::restraint
