#include "sim/fe/queries.h"

#include <cmath>
#include <stdexcept>

#include "sim/fe/assembly.h"
#include "sim/fe/rotation.h"

namespace sim::fe {

Eigen::Vector3d node_position(const SeatModel& m, const SeatState& s, int node) {
  return m.node_p0_W.at(node) + s.node_u_W.at(node);
}

const Eigen::Matrix3d& node_rotation(const SeatState& s, int node) { return s.node_R_W.at(node); }

Eigen::Vector3d node_rotation_vector(const SeatState& s, int node) { return rotation_vector(s.node_R_W.at(node)); }

const BeamResult& beam_result(const SeatState& s, int beam) { return s.beam_result.at(beam); }

Eigen::Matrix<double, 6, 1> support_reaction(const SeatModel& m, const SeatState& s, int node) {
  if (node < 0 || node >= m.nnode) throw std::out_of_range("support_reaction: node index");
  return s.reaction.segment<6>(6 * node);
}

double absorber_stroke(const SeatState& s, int absorber) { return s.absorber_stroke.at(absorber); }
double absorber_force(const SeatState& s, int absorber) { return s.absorber_force.at(absorber); }
bool absorber_bottomed(const SeatModel& m, const SeatState& s, int absorber) {
  // The return mapping stops the stroke at exactly max_stroke, so the comparison is exact.
  return s.absorber_stroke.at(absorber) >= m.absorber_law.at(absorber).max_stroke;
}

std::vector<Eigen::Vector3d> beam_centre_line(const SeatModel& m, const SeatState& s, int e, int nsegments) {
  if (nsegments < 1) throw std::invalid_argument("beam_centre_line: nsegments must be >= 1");
  const auto& nodes = m.beam_node.at(e);
  const Eigen::Vector3d p_i = beam_end_position(m, s, e, 0), p_j = beam_end_position(m, s, e, 1);
  const CorotationalFrame fr =
      corotational_frame(m.beam_R_WE0[e], p_i, p_j, s.node_R_W[nodes[0]], s.node_R_W[nodes[1]],
                         m.beam_frame_weight[e]);
  // End rotations of the element itself (released rotations included).
  const Vector7d d = basic_deformation(fr, m.beam_length0[e]) + m.beam_release[e] * s.beam_history[e].release;
  std::vector<Eigen::Vector3d> line;
  const double l = fr.length;
  for (int k = 0; k <= nsegments; ++k) {
    const double xi = static_cast<double>(k) / nsegments;
    const double n3 = l * xi * (1.0 - xi) * (1.0 - xi), n4 = l * xi * xi * (xi - 1.0);  // Hermite rotation shapes
    const double v = n3 * d(3) + n4 * d(6);     // θz = v′
    const double w = -(n3 * d(2) + n4 * d(5));  // θy = −w′
    line.push_back(p_i + xi * (p_j - p_i) + v * fr.R_WR.col(1) + w * fr.R_WR.col(2));
  }
  return line;
}

std::vector<SnapBeam> snapshot_beams(const SeatModel& m, const SeatState& s, const Eigen::Matrix3d& R_WS,
                                     const Eigen::Vector3d& p_WS, int nsegments) {
  std::vector<SnapBeam> beams;
  for (int e = 0; e < m.nbeam; ++e) {
    SnapBeam b;
    b.element = m.beam_id[e];
    for (const Eigen::Vector3d& p : beam_centre_line(m, s, e, nsegments)) b.centerline_W.push_back(p_WS + R_WS * p);
    const Section& sec = m.section[m.beam_section[e]];
    b.radius = sec.buckling_diameter > 0.0 ? 0.5 * sec.buckling_diameter : std::sqrt(sec.area / 3.14159265358979);
    b.stress = s.beam_result[e].peak_stress;
    b.plastic_strain = s.beam_result[e].peak_plastic_strain;
    for (const Rupture& r : s.ruptures)
      if (r.beam == e) b.broken_end = r.end;
    beams.push_back(std::move(b));
  }
  for (int a = 0; a < m.nabsorber; ++a) {
    SnapBeam b;
    b.element = m.absorber_id[a];
    for (int end = 0; end < 2; ++end) b.centerline_W.push_back(p_WS + R_WS * node_position(m, s, m.absorber_node[a][end]));
    b.radius = 0.01;
    b.is_absorber = true;
    beams.push_back(std::move(b));
  }
  return beams;
}

}  // namespace sim::fe
