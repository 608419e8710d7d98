#include "sim/fe/assembly.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/fe/rotation.h"
#include "sim/fe/section_response.h"

namespace sim::fe {
namespace {

void scatter(const std::array<int, 2>& nodes, const Vector12d& f, const Matrix12d* K, SeatState& s) {
  for (int a = 0; a < 2; ++a) {
    s.ws.f_int.segment<6>(6 * nodes[a]) += f.segment<6>(6 * a);
    if (K == nullptr) continue;
    for (int b = 0; b < 2; ++b) s.ws.K.block<6, 6>(6 * nodes[a], 6 * nodes[b]) += K->block<6, 6>(6 * a, 6 * b);
  }
}

// The precomputed linear response of beam e, or nullptr when it integrates its sections.
const ElasticBasic* linear_basic(const SeatModel& m, int e) {
  if (static_cast<size_t>(e) >= m.beam_elastic.size() || !m.beam_elastic[e]) return nullptr;
  return &*m.beam_elastic[e];
}

// elastic_tangent: the tangent with the element's elastic basic stiffness (virgin sections,
// radial scales 1) in place of its current one; forces and geometric terms as they are.
void assemble_beam(const SeatModel& m, SeatState& s, int e, bool want_tangent, bool elastic_tangent = false) {
  const std::array<int, 2>& nodes = m.beam_node[e];
  const Eigen::Matrix3d& R_i = s.node_R_W[nodes[0]];
  const Eigen::Matrix3d& R_j = s.node_R_W[nodes[1]];
  const Eigen::Vector3d r_i = R_i * m.beam_offset0_W[e][0], r_j = R_j * m.beam_offset0_W[e][1];
  CorotationalFrame frame;
  try {
    frame = corotational_frame(m.beam_R_WE0[e], beam_end_position(m, s, e, 0), beam_end_position(m, s, e, 1), R_i, R_j,
                               m.beam_frame_weight[e]);
  } catch (const std::domain_error& err) {
    throw std::domain_error("element " + std::to_string(m.beam_id[e]) + ": " + err.what());
  }
  BeamTrial& trial = s.ws.beam_trial[e];
  BasicResponse basic;
  const ElasticBasic* elastic = linear_basic(m, e);
  try {
    const Vector7d d = basic_deformation(frame, m.beam_length0[e]);
    if (elastic != nullptr)
      basic = elastic_basic_response(*elastic, m.beam_release[e], d, trial);
    else
      basic = beam_basic_response(m.section[m.beam_section[e]], m.material[m.beam_material[e]], m.beam_length0[e],
                                  m.beam_release[e], s.beam_history[e], d, trial);
  } catch (const std::domain_error& err) {
    throw std::domain_error("element " + std::to_string(m.beam_id[e]) + ": " + err.what());
  }
  if (elastic_tangent && elastic == nullptr)
    basic.K = elastic_basic(m.section[m.beam_section[e]], m.material[m.beam_material[e]], m.beam_length0[e],
                            m.beam_release[e]).K;
  Vector12d f;
  Matrix12d K;
  corotational_response(frame, basic, f, want_tangent ? &K : nullptr);
  trial.end_force_W = f;
  trial.R_WR = frame.R_WR;
  const bool has_offset = !m.beam_offset0_W[e][0].isZero() || !m.beam_offset0_W[e][1].isZero();
  if (has_offset) offset_to_nodes(r_i, r_j, f, want_tangent ? &K : nullptr);
  scatter(nodes, f, want_tangent ? &K : nullptr, s);
}

// Axial spring along the current chord n: f = F·(−n, 0, n, 0); K = k_t·n·nᵀ + (F/l)·(I − n·nᵀ) per block pair.
// elastic_tangent: the axial tangent is the law's elastic slope k, whatever the absorber is doing.
void assemble_absorber(const SeatModel& m, SeatState& s, int a, bool want_tangent, bool elastic_tangent = false) {
  const std::array<int, 2>& nodes = m.absorber_node[a];
  const Eigen::Vector3d chord =
      (m.node_p0_W[nodes[1]] + s.node_u_W[nodes[1]]) - (m.node_p0_W[nodes[0]] + s.node_u_W[nodes[0]]);
  const double l = chord.norm();
  if (!(l > 0.0)) throw std::domain_error("absorber " + std::to_string(m.absorber_id[a]) + ": zero length");
  const Eigen::Vector3d n = chord / l;
  const AbsorberResponse r = absorber_response(m.absorber_law[a], l - m.absorber_length0[a], s.absorber_stroke[a]);
  s.ws.absorber_trial[a] = r.stroke;
  s.ws.absorber_trial_force[a] = r.force;
  Vector12d f = Vector12d::Zero();
  f.segment<3>(0) = -r.force * n;
  f.segment<3>(6) = r.force * n;
  Matrix12d K = Matrix12d::Zero();
  if (want_tangent) {
    const double k = elastic_tangent ? m.absorber_law[a].stiffness : r.tangent;
    const Eigen::Matrix3d k3 = k * n * n.transpose() + (r.force / l) * (Eigen::Matrix3d::Identity() - n * n.transpose());
    K.block<3, 3>(0, 0) = k3;
    K.block<3, 3>(6, 6) = k3;
    K.block<3, 3>(0, 6) = -k3;
    K.block<3, 3>(6, 0) = -k3;
  }
  scatter(nodes, f, want_tangent ? &K : nullptr, s);
}

}  // namespace

Eigen::Vector3d beam_end_position(const SeatModel& m, const SeatState& s, int e, int end) {
  const int n = m.beam_node[e][end];
  return m.node_p0_W[n] + s.node_u_W[n] + s.node_R_W[n] * m.beam_offset0_W[e][end];
}

namespace {

void assemble_all(const SeatModel& m, SeatState& s, bool want_tangent, bool elastic_tangent) {
  s.ws.f_int.setZero(m.ndof());
  if (want_tangent) s.ws.K.setZero(m.ndof(), m.ndof());
  // A ruptured beam carries nothing. Its trial keeps the state it broke in: the structure
  // envelope folds that peak after the solve that opened it (which has re-solved without it).
  for (int e = 0; e < m.nbeam; ++e)
    if (!s.beam_open[e]) assemble_beam(m, s, e, want_tangent, elastic_tangent);
  for (int a = 0; a < m.nabsorber; ++a) assemble_absorber(m, s, a, want_tangent, elastic_tangent);
}

}  // namespace

void assemble(const SeatModel& m, SeatState& s, bool want_tangent) { assemble_all(m, s, want_tangent, false); }

void assemble_elastic_tangent(const SeatModel& m, SeatState& s) { assemble_all(m, s, true, true); }

namespace {

// Marks the free DoFs that no intact element stiffens any more (rupture.h): rotations of a node
// without an intact beam, translations of a node without an intact beam or absorber.
void update_held_dofs(const SeatModel& m, SeatState& s) {
  std::vector<char> has_beam(m.nnode, 0), has_element(m.nnode, 0);
  for (int e = 0; e < m.nbeam; ++e)
    if (!s.beam_open[e])
      for (int n : m.beam_node[e]) has_beam[n] = has_element[n] = 1;
  for (const auto& nodes : m.absorber_node)
    for (int n : nodes) has_element[n] = 1;
  for (int d : m.free_dof) s.dof_held[d] = !(d % 6 < 3 ? has_element[d / 6] : has_beam[d / 6]);
}

// The committed state against the rupture laws: opens the one beam furthest past its law (the
// first in element order on a tie). One a commit: the load it carried redistributes before the
// next is judged (the quasi-static solvers re-solve the same load; rupture.h).
void open_worst_rupture(const SeatModel& m, SeatState& s, double time) {
  if (m.beam_rupture.empty()) return;
  std::optional<Rupture> worst;
  for (int e = 0; e < m.nbeam; ++e) {
    if (s.beam_open[e] || !m.beam_rupture[e].any()) continue;
    const BeamTrial& trial = s.ws.beam_trial[e];
    std::optional<Rupture> rupture =
        check_rupture(m.beam_rupture[e], m.section[m.beam_section[e]], m.material[m.beam_material[e]], trial,
                      {-trial.end_force_W.segment<3>(0), -trial.end_force_W.segment<3>(6)});
    if (!rupture) continue;
    rupture->beam = e;
    keep_worst(worst, *rupture);
  }
  if (!worst) return;
  worst->time = time;
  s.beam_open[worst->beam] = 1;
  s.ruptures.push_back(*worst);
  s.ws.factor.valid = false;  // the tangent had the element in it
  update_held_dofs(m, s);
}

}  // namespace

void commit(const SeatModel& m, SeatState& s, double time) {
  for (int e = 0; e < m.nbeam; ++e) {
    if (s.beam_open[e]) {
      s.beam_result[e] = BeamResult{};
      continue;
    }
    BeamTrial& t = s.ws.beam_trial[e];
    BeamHistory& h = s.beam_history[e];
    BeamResult& r = s.beam_result[e];
    h.release = t.release;
    r.peak_stress = r.peak_plastic_strain = 0.0;
    const Section& section = m.section[m.beam_section[e]];
    const Material& material = m.material[m.beam_material[e]];
    // A linear element left its section state to be formed from the deformation, here.
    if (const ElasticBasic* elastic = linear_basic(m, e))
      elastic_trial_sections(*elastic, section, material, m.beam_length0[e], h, t);
    for (int end = 0; end < 2; ++end) {
      h.fibre[end] = t.fibre[end];
      for (size_t k = 0; k < t.stress[end].size(); ++k) {
        r.peak_stress = std::max(r.peak_stress, std::abs(t.stress[end][k]));
        r.peak_plastic_strain = std::max(r.peak_plastic_strain, std::abs(t.fibre[end][k].plastic_strain));
      }
      if (m.local_buckling && apply_local_buckling(section, material, m.buckling_exponent, t.stress[end], h.radial_scale[end]))
        r.buckled = true;
    }
    const Eigen::Matrix3d Rt = t.R_WR.transpose();
    r.end_i_E << Rt * t.end_force_W.segment<3>(0), Rt * t.end_force_W.segment<3>(3);
    r.end_j_E << Rt * t.end_force_W.segment<3>(6), Rt * t.end_force_W.segment<3>(9);
  }
  for (int a = 0; a < m.nabsorber; ++a) {
    s.absorber_stroke[a] = s.ws.absorber_trial[a];
    s.absorber_force[a] = s.ws.absorber_trial_force[a];
  }
  open_worst_rupture(m, s, time);
}

void apply_increment(const SeatModel& m, SeatState& s, const Eigen::VectorXd& delta) {
  for (int n = 0; n < m.nnode; ++n) {
    s.node_u_W[n] += delta.segment<3>(6 * n);
    // Every non-zero spin counts, however small: Newton's last corrections on short, stiff elements
    // are below 1e-12 rad and still carry residuals above the tolerance (Eigen's isZero() would
    // drop them and stall Newton). A zero spin is skipped only to save the product.
    const Eigen::Vector3d spin = delta.segment<3>(6 * n + 3);
    if (spin != Eigen::Vector3d::Zero()) s.node_R_W[n] = rotation_from_vector(spin) * s.node_R_W[n];
  }
}

}  // namespace sim::fe
