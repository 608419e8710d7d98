#include "sim/fe/dynamic_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/fe/assembly.h"
#include "sim/fe/rotation.h"

namespace sim::fe {
namespace {

double dof_mass(const SeatModel& m, int dof) {
  return dof % 6 < 3 ? m.node_mass[dof / 6] : m.node_rotary_inertia[dof / 6];
}

Eigen::VectorXd total_load(const SeatModel& m, double time, const Eigen::VectorXd& load) {
  Eigen::VectorXd f = load;
  for (const SeatModel::NodalLoad& l : m.nodal_load) f(6 * l.node + l.dof) += l.value(time);
  return f;
}

// a = M⁻¹·(F^E − F^I) − c·v on the Free DoFs; 0 elsewhere.
void accelerations(const SeatModel& m, SeatState& s, const Eigen::VectorXd& f_ext, double c) {
  for (int n = 0; n < m.nnode; ++n) {
    s.node_a_W[n].setZero();
    s.node_alpha_W[n].setZero();
  }
  for (int d : m.free_dof) {
    const int node = d / 6, k = d % 6;
    const double mass = dof_mass(m, d);
    if (!(mass > 0.0)) throw std::invalid_argument("step_explicit: free DoF of node " + std::to_string(m.node_id[node]) + " has no mass");
    const double force = f_ext(d) - s.ws.f_int(d);
    if (k < 3) s.node_a_W[node](k) = force / mass - c * s.node_v_W[node](k);
    else s.node_alpha_W[node](k - 3) = force / mass - c * s.node_w_W[node](k - 3);
  }
}

}  // namespace

double stable_time_step(const SeatModel& m, SeatState& s, double safety) {
  // The elastic stiffness, not the current tangent: a stroking absorber on a flat plateau has a zero
  // tangent (the bound was infinite, and the dynamic seat took no substeps), and any plastic section
  // or stroking absorber may unload along its elastic slope in the next step.
  assemble_elastic_tangent(m, s);
  double omega2 = 0.0;
  for (int a : m.free_dof) {
    double row = 0.0;
    for (int b : m.free_dof) row += std::abs(s.ws.K(a, b)) / std::sqrt(dof_mass(m, a) * dof_mass(m, b));
    omega2 = std::max(omega2, row);
  }
  return omega2 > 0.0 ? safety * 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

void step_explicit(const SeatModel& m, SeatState& s, double dt, const Eigen::VectorXd& load, double c) {
  step_explicit_coupled(m, s, dt, [&load](const SeatState&) { return load; }, c);
}

void step_explicit_coupled(const SeatModel& m, SeatState& s, double dt,
                           const std::function<Eigen::VectorXd(const SeatState&)>& load_at, double c) {
  if (!(dt > 0.0)) throw std::invalid_argument("step_explicit: dt must be positive");
  const double t1 = s.time + dt;
  // Half-step velocities and the new configuration on the Free DoFs.
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(m.ndof());
  for (int d : m.free_dof) {
    const int node = d / 6, k = d % 6;
    if (k < 3) {
      s.node_v_W[node](k) += 0.5 * dt * s.node_a_W[node](k);
      delta(d) = dt * s.node_v_W[node](k);
    } else {
      s.node_w_W[node](k - 3) += 0.5 * dt * s.node_alpha_W[node](k - 3);
      delta(d) = dt * s.node_w_W[node](k - 3);
    }
  }
  apply_increment(m, s, delta);
  for (int d = 0; d < m.ndof(); ++d) {  // Prescribed DoFs follow their tables
    if (m.dof_code[d] != DofCode::Prescribed) continue;
    const int node = d / 6, k = d % 6;
    const double value = m.dof_prescribed[d](t1);
    if (k < 3) {
      s.node_v_W[node](k) = (value - s.node_u_W[node](k)) / dt;
      s.node_u_W[node](k) = value;
    } else {
      const double step = value - s.prescribed_rotation[d];
      s.node_w_W[node](k - 3) = step / dt;
      s.node_R_W[node] = rotation_from_vector(step * Eigen::Vector3d::Unit(k - 3)) * s.node_R_W[node];
      s.prescribed_rotation[d] = value;
    }
  }
  assemble(m, s, false);
  const Eigen::VectorXd load = load_at(s);
  if (load.size() != m.ndof()) throw std::invalid_argument("step_explicit: the load has the wrong size");
  const Eigen::VectorXd f_ext = total_load(m, t1, load);
  accelerations(m, s, f_ext, c);
  for (int d : m.free_dof) {
    const int node = d / 6, k = d % 6;
    if (k < 3) s.node_v_W[node](k) += 0.5 * dt * s.node_a_W[node](k);
    else s.node_w_W[node](k - 3) += 0.5 * dt * s.node_alpha_W[node](k - 3);
  }
  commit(m, s, t1);
  s.reaction = s.ws.f_int - f_ext;
  for (int d : m.free_dof) s.reaction(d) = 0.0;
  s.external_load = f_ext;
  s.user_load = load;
  s.time = t1;
  if (!s.ws.f_int.allFinite()) throw DivergenceError(t1, "seat FE", "internal force", s.ws.f_int.norm());
}

}  // namespace sim::fe
