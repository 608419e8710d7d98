#include "sim/fe/static_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/core/error.h"
#include "sim/core/number_text.h"
#include "sim/fe/assembly.h"
#include "sim/fe/rotation.h"

namespace sim::fe {
namespace {

// Configuration and history needed to undo a failed step.
struct Snapshot {
  std::vector<Eigen::Vector3d> u;
  std::vector<Eigen::Matrix3d> R;
  std::vector<double> prescribed_rotation;
};

Snapshot save(const SeatState& s) { return {s.node_u_W, s.node_R_W, s.prescribed_rotation}; }
void restore(const Snapshot& snap, SeatState& s) {
  s.node_u_W = snap.u;
  s.node_R_W = snap.R;
  s.prescribed_rotation = snap.prescribed_rotation;
}

Eigen::VectorXd model_loads(const SeatModel& m, double time) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.ndof());
  for (const SeatModel::NodalLoad& l : m.nodal_load) f(6 * l.node + l.dof) += l.value(time);
  return f;
}

// Moves the Prescribed DoFs to their values at `time`.
void impose_supports(const SeatModel& m, SeatState& s, double time) {
  for (int d = 0; d < m.ndof(); ++d) {
    if (m.dof_code[d] != DofCode::Prescribed) continue;
    const int node = d / 6, k = d % 6;
    const double value = m.dof_prescribed[d](time);
    if (k < 3) {
      s.node_u_W[node](k) = value;
    } else {
      s.node_R_W[node] = rotation_from_vector((value - s.prescribed_rotation[d]) * Eigen::Vector3d::Unit(k - 3)) *
                         s.node_R_W[node];
      s.prescribed_rotation[d] = value;
    }
  }
}

// The free DoFs of a full vector (a residual or a load: the right-hand side of a solve). A held
// DoF (rupture.h) gets 0, so that with its identity row in K_T it does not move.
Eigen::VectorXd gather_free(const SeatModel& m, const SeatState& s, const Eigen::VectorXd& full) {
  Eigen::VectorXd v(m.free_dof.size());
  for (size_t i = 0; i < m.free_dof.size(); ++i) v(i) = s.dof_held[m.free_dof[i]] ? 0.0 : full(m.free_dof[i]);
  return v;
}

Eigen::VectorXd scatter_free(const SeatModel& m, const Eigen::VectorXd& free) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(m.ndof());
  for (size_t i = 0; i < m.free_dof.size(); ++i) full(m.free_dof[i]) = free(i);
  return full;
}

// Free–free block of K_T into the sparse matrix (pattern from the element connectivity, built and
// analysed once), then the numerical LU. K_T is not symmetric (geometric terms), hence LU.
void build_pattern(const SeatModel& m, SeatState& s) {
  std::vector<int> free_index(m.ndof(), -1);
  for (size_t i = 0; i < m.free_dof.size(); ++i) free_index[m.free_dof[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> entries;
  auto couple = [&](int na, int nb) {
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const int fa = free_index[6 * na + a], fb = free_index[6 * nb + b];
        if (fa >= 0 && fb >= 0) entries.emplace_back(fa, fb, 1.0);
      }
  };
  for (int n = 0; n < m.nnode; ++n) couple(n, n);
  for (const auto& e : m.beam_node) couple(e[0], e[1]), couple(e[1], e[0]);
  for (const auto& e : m.absorber_node) couple(e[0], e[1]), couple(e[1], e[0]);
  for (int a : s.ws.coupled_nodes)
    for (int b : s.ws.coupled_nodes) couple(a, b);
  const int nf = static_cast<int>(m.free_dof.size());
  s.ws.K_free.resize(nf, nf);
  s.ws.K_free.setFromTriplets(entries.begin(), entries.end(), [](double a, double) { return a; });
  s.ws.K_free.makeCompressed();
  s.ws.factor.lu.analyzePattern(s.ws.K_free);
  s.ws.factor.analysed = true;
}

void factorise(const SeatModel& m, SeatState& s) {
  if (!s.ws.factor.analysed) build_pattern(m, s);
  Eigen::SparseMatrix<double>& K = s.ws.K_free;
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int row_dof = m.free_dof[it.row()], col_dof = m.free_dof[col];
      // A held DoF's row and column are the identity's: nothing stiffens it after a rupture.
      if (s.dof_held[row_dof] || s.dof_held[col_dof]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
      else it.valueRef() = s.ws.K(row_dof, col_dof);
    }
  s.ws.factor.lu.factorize(K);
  s.ws.factor.valid = s.ws.factor.lu.info() == Eigen::Success;
  ++s.tangent_factorisations;
}

}  // namespace

// Round-off floor of the residual (N, N·m). An element's end forces are its stiffness times its
// deformation, and the deformation is a difference of node coordinates, each held to ε·|p_k|
// (ε = 2.2e-16): a chord is resolved to that however short the element is. Along the chord n the
// error is δ_a = ε·Σ_k |n_k|·(|a_k| + |b_k|) (a, b its ends), across it δ_t = ε·Σ_k √(1 − n_k²)·
// (|a_k| + |b_k|); the node triads' rotations are held to ε. So the end forces carry about
// EA/l·δ_a + 12EI/l³·δ_t + 6EI/l²·ε and the end moments 6EI/l²·δ_t + (4EI + GJ)/l·ε (an absorber
// k·δ_a). These add at each node over its elements, and the residual norm sums the free DoFs' errors
// in quadrature (they are independent). The former floor, 1e-13·max EA, was blind to the length
// and sat below the round-off of short elements (an elastic portal frame of 64 elements a member
// could not converge). Measured stagnation is 6.5–34× below this estimate
// (PortalFrame.ResidualFloorIsTheRoundOffOfTheElements), so it is used without a margin.
double residual_floor(const SeatModel& m, const SeatState& s) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  std::vector<double> force(m.nnode, 0.0), moment(m.nnode, 0.0);  // round-off per node, N and N·m
  auto chord_errors = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& along, double& across) {
    const Eigen::Vector3d n = (b - a).normalized(), size = a.cwiseAbs() + b.cwiseAbs();
    along = across = 0.0;
    for (int k = 0; k < 3; ++k) {
      along += eps * std::abs(n(k)) * size(k);
      across += eps * std::sqrt(std::max(0.0, 1.0 - n(k) * n(k))) * size(k);
    }
  };
  for (int e = 0; e < m.nbeam; ++e) {
    if (s.beam_open[e]) continue;  // a ruptured beam carries nothing
    const Section& section = m.section[m.beam_section[e]];
    const Material& material = m.material[m.beam_material[e]];
    const double l = m.beam_length0[e], EI = material.E * std::max(section.Iy, section.Iz);
    double along = 0.0, across = 0.0;
    chord_errors(beam_end_position(m, s, e, 0), beam_end_position(m, s, e, 1), along, across);
    const double f = material.E * section.area / l * along + 12.0 * EI / (l * l * l) * across + 6.0 * EI / (l * l) * eps;
    const double mo = 6.0 * EI / (l * l) * across + (4.0 * EI + material.G * section.J) / l * eps;
    for (int node : m.beam_node[e]) force[node] += f, moment[node] += mo;
  }
  for (int a = 0; a < m.nabsorber; ++a) {
    const std::array<int, 2>& nodes = m.absorber_node[a];
    double along = 0.0, across = 0.0;
    chord_errors(m.node_p0_W[nodes[0]] + s.node_u_W[nodes[0]], m.node_p0_W[nodes[1]] + s.node_u_W[nodes[1]], along, across);
    for (int node : nodes) force[node] += m.absorber_law[a].stiffness * along;
  }
  double sum = 0.0;
  for (int d : m.free_dof) sum += std::pow(d % 6 < 3 ? force[d / 6] : moment[d / 6], 2);
  return std::sqrt(sum);
}

namespace {

// `floor`: residual_floor of the converged configuration the step starts from, not of the
// iterate: an iterate that diverges to huge coordinates would raise its own floor and pass.
bool converged(const Eigen::VectorXd& residual, const Eigen::VectorXd& f_ext, const Eigen::VectorXd& f_int,
               const SolveOptions& o, double floor, double load_tolerance = 0.0) {
  const double scale = std::max(f_ext.norm(), f_int.norm());
  return residual.norm() <= std::max({o.force_tolerance * scale, floor, load_tolerance}) && residual.allFinite();
}

// The external load of a (sub)step, F^E(u) = fixed + factor·L(u), and its stiffness −factor·∂L/∂u.
struct StepLoad {
  Eigen::VectorXd fixed;
  double factor = 1.0;
  const ConfigurationLoad* load = nullptr;
  Eigen::MatrixXd* stiffness = nullptr;  // −∂L/∂u (ndof × ndof), empty for a constant load
  double floor = 0.0;                     // residual_floor at the step's start
  // Predict with the elastic tangent: the step releases a ruptured element's load, so the
  // structure unloads, and points sitting on their yield surface would give the plastic slope.
  bool elastic_predictor = false;
};

// Internal force into state.ws (and the tangent K_T − factor·∂L/∂u when want_tangent); returns F^E.
Eigen::VectorXd assemble_step(const SeatModel& m, SeatState& s, const StepLoad& load, bool want_tangent,
                              bool elastic_tangent = false) {
  if (want_tangent && elastic_tangent) assemble_elastic_tangent(m, s);
  else assemble(m, s, want_tangent);
  if (want_tangent && load.stiffness->size() > 0) s.ws.K += load.factor * *load.stiffness;
  return load.fixed + load.factor * load.load->evaluate(s);
}

// −∂L/∂u by forward differences over the load's DoFs at the state's configuration (empty if the
// load depends on none). The step is small against the seat (m) and large against round-off.
Eigen::MatrixXd load_stiffness(const SeatModel& m, SeatState& s, const ConfigurationLoad& load) {
  if (load.dofs.empty()) return {};
  constexpr double kStep = 1e-7;  // m or rad
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m.ndof(), m.ndof());
  const Eigen::VectorXd L0 = load.evaluate(s);
  const Snapshot snap = save(s);
  Eigen::VectorXd du = Eigen::VectorXd::Zero(m.ndof());
  for (int d : load.dofs) {
    du(d) = kStep;
    apply_increment(m, s, du);
    K.col(d) = -(load.evaluate(s) - L0) / kStep;
    restore(snap, s);
    du(d) = 0.0;
  }
  return K;
}

// Nodes that a load stiffness couples (its DoFs' nodes and the nodes it loads), sorted.
std::vector<int> coupled_nodes(const SeatModel& m, const ConfigurationLoad& load, const Eigen::MatrixXd& K) {
  std::vector<char> coupled(m.nnode, 0);  // (every solve: a mark per node, not a std::set)
  for (int d : load.dofs) {
    coupled[d / 6] = 1;
    for (int r = 0; r < m.ndof(); ++r)
      if (K(r, d) != 0.0) coupled[r / 6] = 1;
  }
  std::vector<int> nodes;
  for (int n = 0; n < m.nnode; ++n)
    if (coupled[n]) nodes.push_back(n);
  return nodes;
}

// Newton under the step's external load, with a backtracking line search on |r| (a plastic or
// buckled point can make the full Newton step overshoot); false if not converged. Iterations are
// added to *iterations; *f_ext receives the load at the last configuration.
bool newton_load(const SeatModel& m, SeatState& s, const StepLoad& load, const SolveOptions& o, int* iterations,
                 Eigen::VectorXd* f_ext) {
  // K_T is formed with the internal force whenever the next iteration will factorise it, so that
  // an accepted full step costs one assembly.
  auto wants_tangent = [&](int iter) { return !o.reuse_tangent || !s.ws.factor.valid || iter >= 4; };
  bool have_tangent = wants_tangent(0);
  *f_ext = assemble_step(m, s, load, have_tangent);
  Eigen::VectorXd residual = gather_free(m, s, *f_ext - s.ws.f_int);
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    if (converged(residual, *f_ext, s.ws.f_int, o, load.floor, load.load->tolerance)) return true;
    if (wants_tangent(iter)) {
      // Slow convergence: the load's stiffness may have changed too (a belt wraps, a contact closes).
      if (iter >= 4 && load.stiffness->size() > 0) {
        *load.stiffness = load_stiffness(m, s, *load.load);
        have_tangent = false;
      }
      if (!have_tangent) assemble_step(m, s, load, true);
      factorise(m, s);
    }
    if (!s.ws.factor.valid) return false;  // singular tangent
    const Eigen::VectorXd delta = s.ws.factor.lu.solve(residual);
    if (!delta.allFinite()) return false;
    const Snapshot before = save(s);
    const double r0 = residual.norm();
    double step = 1.0;
    for (int cut = 0;; ++cut) {
      apply_increment(m, s, scatter_free(m, step * delta));
      have_tangent = wants_tangent(iter + 1);
      *f_ext = assemble_step(m, s, load, have_tangent);
      residual = gather_free(m, s, *f_ext - s.ws.f_int);
      // Accept when |r| fell by step/2 (sufficient decrease; a zig-zag across plastic kinks fails it).
      if (residual.norm() <= (1.0 - 0.5 * step) * r0 || cut == 4 || !residual.allFinite()) break;
      restore(before, s);
      step *= 0.5;
    }
    ++*iterations;
  }
  return false;
}

void finish(const SeatModel& m, SeatState& s, const Eigen::VectorXd& f_ext, double time) {
  commit(m, s, time);
  s.reaction = s.ws.f_int - f_ext;
  for (int d : m.free_dof) s.reaction(d) = 0.0;
  s.external_load = f_ext;
}

// The body a divergence names: the seat, and the rupture that may have left it a mechanism.
std::string seat_failing(const SeatModel& m, const SeatState& s) {
  if (s.ruptures.empty()) return "seat FE";
  const Rupture& last = s.ruptures.back();
  return "seat FE after the rupture of element " + std::to_string(m.beam_id[last.beam]) + " at t = " +
         number_text(last.time) + " s (a structure that broke loose has no quasi-static equilibrium)";
}

int free_position(const SeatModel& m, int dof) {
  const auto it = std::find(m.free_dof.begin(), m.free_dof.end(), dof);
  if (it == m.free_dof.end()) throw std::invalid_argument("control DoF " + std::to_string(dof) + " is not a free DoF");
  return static_cast<int>(it - m.free_dof.begin());
}

void check_load_size(const SeatModel& m, const Eigen::VectorXd& load) {
  if (load.size() != m.ndof())
    throw std::invalid_argument("load vector has " + std::to_string(load.size()) + " entries, the seat has " +
                                std::to_string(m.ndof()) + " DoFs");
}

}  // namespace

Eigen::VectorXd zero_load(const SeatModel& m) { return Eigen::VectorXd::Zero(m.ndof()); }

void add_nodal_load(const SeatModel& m, Eigen::VectorXd& load, int node, const Eigen::Vector3d& F_W,
                    const Eigen::Vector3d& M_W) {
  if (node < 0 || node >= m.nnode) throw std::invalid_argument("add_nodal_load: node index out of range");
  load.segment<3>(6 * node) += F_W;
  load.segment<3>(6 * node + 3) += M_W;
}

double dof_value(const SeatModel& m, const SeatState& s, int dof) {
  const int node = dof / 6, k = dof % 6;
  if (k < 3) return s.node_u_W[node](k);
  (void)m;
  return rotation_vector(s.node_R_W[node])(k - 3);
}

namespace {

// Linear predictor of a step: with K_T at the converged configuration, the free DoFs move by
// K_ff⁻¹·(F^E − F^I − K_fp·ΔU_p) while the prescribed DoFs take their new values ΔU_p. This keeps a
// large prescribed motion (the floor warp) from being imposed as a jump on the adjacent elements.
void predict(const SeatModel& m, SeatState& s, const StepLoad& load, double time) {
  if (m.free_dof.empty()) {  // every DoF supported (e.g. an element driven at both ends): nothing to solve
    impose_supports(m, s, time);
    return;
  }
  const Eigen::VectorXd f_ext = assemble_step(m, s, load, true, load.elastic_predictor);
  Eigen::VectorXd du_p = Eigen::VectorXd::Zero(m.ndof());
  for (int d = 0; d < m.ndof(); ++d) {
    if (m.dof_code[d] != DofCode::Prescribed) continue;
    const double value = m.dof_prescribed[d](time);
    du_p(d) = d % 6 < 3 ? value - s.node_u_W[d / 6](d % 6) : value - s.prescribed_rotation[d];
  }
  factorise(m, s);
  if (!s.ws.factor.valid) return;  // Newton will report the singular tangent
  const Eigen::VectorXd rhs = gather_free(m, s, f_ext - s.ws.f_int - s.ws.K * du_p);
  const Eigen::VectorXd du_f = s.ws.factor.lu.solve(rhs);
  if (du_f.allFinite()) apply_increment(m, s, scatter_free(m, du_f));
  impose_supports(m, s, time);
}

// (ndof) free-DoF increment from configuration `from` to the state's: displacements and the
// spatial rotation vectors of R·R_fromᵀ (apply_increment's convention); zero on supported DoFs.
Eigen::VectorXd free_increment(const SeatModel& m, const Snapshot& from, const SeatState& s) {
  Eigen::VectorXd du = Eigen::VectorXd::Zero(m.ndof());
  for (int n = 0; n < m.nnode; ++n) {
    du.segment<3>(6 * n) = s.node_u_W[n] - from.u[n];
    du.segment<3>(6 * n + 3) = rotation_vector(s.node_R_W[n] * from.R[n].transpose());
  }
  for (int d = 0; d < m.ndof(); ++d)
    if (m.dof_code[d] != DofCode::Free) du(d) = 0.0;
  return du;
}

}  // namespace

SolveReport solve_equilibrium(const SeatModel& m, SeatState& s, double time, const Eigen::VectorXd& load,
                              const SolveOptions& o) {
  check_load_size(m, load);
  return solve_equilibrium(m, s, time, ConfigurationLoad{[&load](const SeatState&) { return load; }, {}}, o);
}

SolveReport solve_equilibrium(const SeatModel& m, SeatState& s, double time, const ConfigurationLoad& load,
                              const SolveOptions& o) {
  SolveReport report;
  // The substeps run from (t0, load0): the last converged state, or the last rupture's.
  double t0 = s.time;
  Eigen::VectorXd load0 = s.user_load;
  const double t_begin = t0;
  // The load's stiffness: none for a constant load; else differentiated now, or, with
  // reuse_tangent, the last solve's estimate (Newton re-differentiates when convergence is slow).
  Eigen::MatrixXd constant_load;
  Eigen::MatrixXd& stiffness = load.dofs.empty() ? constant_load : s.ws.load_stiffness;
  if (!load.dofs.empty()) {
    if (!o.reuse_tangent || stiffness.rows() != m.ndof()) stiffness = load_stiffness(m, s, load);
    std::vector<int> nodes = coupled_nodes(m, load, stiffness);
    if (nodes != s.ws.coupled_nodes) {  // a new sparsity pattern
      s.ws.coupled_nodes = std::move(nodes);
      s.ws.factor.analysed = s.ws.factor.valid = false;
    }
  }
  const Snapshot start = save(s);
  const size_t ruptures_at_start = s.ruptures.size();  // a rate across a rupture would not extrapolate
  double done = 0.0, step = 1.0;
  int bisections = 0;
  bool released = false;  // the last substep opened an element
  while (done < 1.0) {
    // After a rupture, first a substep of zero length: the load of the rupture's state, held.
    const double target = released ? 0.0 : std::min(1.0, done + step);
    const double t = t0 + target * (time - t0);
    const Eigen::VectorXd f_model = model_loads(m, t);
    StepLoad step_load{f_model + (1.0 - target) * load0, target, &load, &stiffness, residual_floor(m, s), released};
    const Snapshot snap = save(s);
    int iterations = 0;
    bool ok = false;
    Eigen::VectorXd f_ext;
    try {
      if (!o.reuse_tangent || !s.ws.factor.valid || released) predict(m, s, step_load, t);
      else impose_supports(m, s, t);
      if (o.extrapolate && s.ws.rate.size() == m.ndof()) apply_increment(m, s, (t - s.time) * s.ws.rate);
      ok = newton_load(m, s, step_load, o, &iterations, &f_ext);
    } catch (const std::domain_error&) {
      ok = false;
    }
    report.iterations += iterations;
    if (ok) {
      const size_t ruptures = s.ruptures.size();
      finish(m, s, f_ext, t);
      s.time = t;
      s.user_load = f_ext - f_model;
      released = s.ruptures.size() > ruptures;
      if (released) {  // an element broke: the same load again without it, then on from there
        t0 = t;
        load0 = s.user_load;
        done = 0.0;
        step = 1.0;
        bisections = 0;
        continue;
      }
      done = target;
      ++report.substeps;
      if (iterations <= 6) step *= 2.0;  // an easy step: try a longer one
      continue;
    }
    restore(snap, s);
    s.ws.factor.valid = false;
    s.ws.rate.resize(0);  // retry from the converged configuration: an extrapolated start may be the trouble
    if (++bisections > o.max_bisections)
      throw DivergenceError(t, seat_failing(m, s), "equilibrium residual after bisections", static_cast<double>(bisections));
    step *= 0.5;
  }
  s.newton_iterations = report.iterations;
  if (o.extrapolate) {
    if (time > t_begin && s.ruptures.size() == ruptures_at_start) s.ws.rate = free_increment(m, start, s) / (time - t_begin);
    else s.ws.rate.resize(0);
  }
  return report;
}

LoadPath solve_load_control(const SeatModel& m, SeatState& s, const Eigen::VectorXd& reference_load,
                            const std::vector<double>& load_factors, int control_dof, const SolveOptions& o) {
  check_load_size(m, reference_load);
  LoadPath path;
  for (double lambda : load_factors) {
    solve_equilibrium(m, s, s.time, lambda * reference_load, o);
    path.points.push_back({lambda, dof_value(m, s, control_dof)});
    path.limit_load_factor = std::max(path.limit_load_factor, lambda);
  }
  return path;
}

namespace {

// One displacement-controlled step to `target` (Batoz–Dhatt): K·δu_r = r, K·δu_F = F_ref,
// δλ = (Δc − δu_r,c)/δu_F,c, δu = δu_r + δλ·δu_F. False if not converged (state undefined).
// `released`: the step follows a rupture, so its first iteration takes the elastic tangent (the
// structure unloads; StepLoad::elastic_predictor).
bool displacement_step(const SeatModel& m, SeatState& s, const Eigen::VectorXd& reference_load, int control_dof,
                       int c, double target, const SolveOptions& o, double& lambda, bool released) {
  const Eigen::VectorXd f_ref_free = gather_free(m, s, reference_load);
  const double floor = residual_floor(m, s);
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    if (iter == 0 && released) assemble_elastic_tangent(m, s);
    else assemble(m, s, true);
    const Eigen::VectorXd f_ext = lambda * reference_load + model_loads(m, s.time);
    const Eigen::VectorXd residual = gather_free(m, s, f_ext - s.ws.f_int);
    const double control_error = target - dof_value(m, s, control_dof);
    if (iter > 0 && converged(residual, f_ext, s.ws.f_int, o, floor) && std::abs(control_error) < 1e-12) {
      finish(m, s, f_ext, s.time);
      return true;
    }
    factorise(m, s);
    if (!s.ws.factor.valid) return false;
    const Eigen::VectorXd du_r = s.ws.factor.lu.solve(residual);
    const Eigen::VectorXd du_f = s.ws.factor.lu.solve(f_ref_free);
    if (!(std::abs(du_f(c)) > 1e-300) || !du_r.allFinite() || !du_f.allFinite()) return false;
    const double dlambda = (control_error - du_r(c)) / du_f(c);
    lambda += dlambda;
    apply_increment(m, s, scatter_free(m, du_r + dlambda * du_f));
  }
  return false;
}

}  // namespace

LoadPath solve_displacement_control(const SeatModel& m, SeatState& s, const Eigen::VectorXd& reference_load,
                                    int control_dof, const std::vector<double>& targets, const SolveOptions& o) {
  check_load_size(m, reference_load);
  const int c = free_position(m, control_dof);
  // λ of the current state: the projection of the applied user load on the reference.
  double lambda = reference_load.squaredNorm() > 0.0 ? s.user_load.dot(reference_load) / reference_load.squaredNorm() : 0.0;
  LoadPath path;
  double max_lambda = -std::numeric_limits<double>::infinity();
  for (double target : targets) {
    // Cut the increment in halves when a step fails (as solve_equilibrium does).
    const double start = dof_value(m, s, control_dof);
    double done = 0.0, step = 1.0;
    int bisections = 0;
    bool released = false;  // the last step opened an element: the same target again
    while (done < 1.0 || released) {
      const double next = released ? done : std::min(1.0, done + step);
      const Snapshot snap = save(s);
      const double lambda0 = lambda;
      bool ok = false;
      const size_t ruptures = s.ruptures.size();
      try {
        ok = displacement_step(m, s, reference_load, control_dof, c, start + next * (target - start), o, lambda,
                               released);
      } catch (const std::domain_error&) {
        ok = false;
      }
      if (ok) {
        s.user_load = lambda * reference_load;
        released = s.ruptures.size() > ruptures;
        if (released) max_lambda = std::max(max_lambda, lambda);  // the load it broke at, before it redistributes
        done = next;
        continue;
      }
      restore(snap, s);
      lambda = lambda0;
      if (++bisections > o.max_bisections)
        throw DivergenceError(s.time, seat_failing(m, s), "displacement control did not converge at target", target);
      step *= 0.5;
    }
    path.points.push_back({lambda, target});
    if (lambda > max_lambda) {
      max_lambda = lambda;
    } else if (lambda < max_lambda * (1.0 - 1e-6)) {
      path.limit_passed = true;
    }
  }
  path.limit_load_factor = max_lambda;
  return path;
}

namespace {

// One arc-length step of length dl from the converged state; `direction` is the previous step's
// ΔU (empty on the first step) and receives this step's. False if not converged.
bool arc_length_step(const SeatModel& m, SeatState& s, const Eigen::VectorXd& reference_load, double dl,
                     const SolveOptions& o, double& lambda, Eigen::VectorXd& direction) {
  const Eigen::VectorXd f_ref = gather_free(m, s, reference_load);
  const double floor = residual_floor(m, s);
  assemble(m, s, true);
  factorise(m, s);
  if (!s.ws.factor.valid) return false;
  // Predictor along the tangent, oriented to continue the previous step.
  Eigen::VectorXd du_f = s.ws.factor.lu.solve(f_ref);
  double dlambda = dl / du_f.norm();
  if (direction.size() == du_f.size() && du_f.dot(direction) < 0.0) dlambda = -dlambda;
  Eigen::VectorXd du = dlambda * du_f;
  lambda += dlambda;
  apply_increment(m, s, scatter_free(m, du));
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    assemble(m, s, true);
    const Eigen::VectorXd f_ext = lambda * reference_load + model_loads(m, s.time);
    const Eigen::VectorXd residual = gather_free(m, s, f_ext - s.ws.f_int);
    if (converged(residual, f_ext, s.ws.f_int, o, floor)) {
      finish(m, s, f_ext, s.time);
      direction = du;
      return true;
    }
    factorise(m, s);
    if (!s.ws.factor.valid) return false;
    const Eigen::VectorXd du_r = s.ws.factor.lu.solve(residual);
    du_f = s.ws.factor.lu.solve(f_ref);
    // |du + du_r + δλ·du_f|² = dl²: a·δλ² + b·δλ + c = 0; take the root that keeps going forward.
    const Eigen::VectorXd base = du + du_r;
    const double a = du_f.squaredNorm(), b = 2.0 * du_f.dot(base), c = base.squaredNorm() - dl * dl;
    const double disc = b * b - 4.0 * a * c;
    if (!(disc >= 0.0) || !(a > 0.0)) return false;
    const double r1 = (-b + std::sqrt(disc)) / (2.0 * a), r2 = (-b - std::sqrt(disc)) / (2.0 * a);
    const double d1 = (base + r1 * du_f).dot(du), d2 = (base + r2 * du_f).dot(du);
    const double dl_iter = d1 >= d2 ? r1 : r2;
    const Eigen::VectorXd correction = du_r + dl_iter * du_f;
    du += correction;
    lambda += dl_iter;
    apply_increment(m, s, scatter_free(m, correction));
  }
  return false;
}

}  // namespace

LoadPath solve_arc_length(const SeatModel& m, SeatState& s, const Eigen::VectorXd& reference_load, int monitor_dof,
                          double arc_length, int nsteps, const SolveOptions& o) {
  check_load_size(m, reference_load);
  if (!(arc_length > 0.0)) throw std::invalid_argument("solve_arc_length: arc_length must be positive");
  double lambda = reference_load.squaredNorm() > 0.0 ? s.user_load.dot(reference_load) / reference_load.squaredNorm() : 0.0;
  Eigen::VectorXd direction;
  LoadPath path;
  double max_lambda = -std::numeric_limits<double>::infinity();
  for (int step = 0; step < nsteps; ++step) {
    double dl = arc_length;
    for (int bisections = 0;; ++bisections) {
      const Snapshot snap = save(s);
      const double lambda0 = lambda;
      const Eigen::VectorXd direction0 = direction;
      bool ok = false;
      try {
        ok = arc_length_step(m, s, reference_load, dl, o, lambda, direction);
      } catch (const std::domain_error&) {
        ok = false;
      }
      if (ok) break;
      restore(snap, s);
      lambda = lambda0;
      direction = direction0;
      if (bisections >= o.max_bisections)
        throw DivergenceError(s.time, seat_failing(m, s), "arc-length step did not converge, arc length", dl);
      dl *= 0.5;
    }
    s.user_load = lambda * reference_load;
    path.points.push_back({lambda, dof_value(m, s, monitor_dof)});
    if (lambda > max_lambda) {
      max_lambda = lambda;
    } else if (lambda < max_lambda * (1.0 - 1e-6)) {
      path.limit_passed = true;
    }
  }
  path.limit_load_factor = max_lambda;
  return path;
}

}  // namespace sim::fe
