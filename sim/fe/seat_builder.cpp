#include "sim/fe/seat_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "sim/fe/rotation.h"

namespace sim::fe {
namespace {

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

// id → index with a message naming the owner and the valid range.
class IdMap {
 public:
  IdMap(const char* kind) : kind_(kind) {}
  void add(int id, int index, const std::string& owner) {
    if (!map_.emplace(id, index).second) fail(owner + ": duplicate " + kind_ + " id " + std::to_string(id));
  }
  int at(int id, const std::string& owner) const {
    const auto it = map_.find(id);
    if (it != map_.end()) return it->second;
    std::string range = map_.empty() ? "none defined"
                                     : std::to_string(map_.begin()->first) + ".." + std::to_string(map_.rbegin()->first);
    fail(owner + ": " + kind_ + " " + std::to_string(id) + " does not exist (" + kind_ + "s " + range + ")");
  }

 private:
  const char* kind_;
  std::map<int, int> map_;
};

// Element frame of SOM-TA fig. 19: x along i→j, y in the plane of x and the reference point.
Eigen::Matrix3d element_frame(const Eigen::Vector3d& x_axis, const Eigen::Vector3d& towards_reference,
                              const std::string& owner) {
  Eigen::Vector3d y = towards_reference - towards_reference.dot(x_axis) * x_axis;
  if (y.norm() < 1e-6 * towards_reference.norm() || towards_reference.norm() == 0.0)
    fail(owner + ": reference point lies on the element axis");
  y.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x_axis;
  R.col(1) = y;
  R.col(2) = x_axis.cross(y);
  return R;
}

void validate_rupture(const RuptureLaw& law, const std::string& owner) {
  if (law.strain && !(*law.strain > 0.0)) fail(owner + ": the rupture strain must be positive");
  if (law.stress && !(*law.stress > 0.0)) fail(owner + ": the rupture stress must be positive");
  for (int end = 0; end < 2; ++end) {
    const std::optional<FittingLaw>& f = law.fitting[end];
    if (f && !(f->allowable_load > 0.0)) fail(owner + ": the fitting's allowable load must be positive");
    if (f && !(f->fitting_factor >= 1.0)) fail(owner + ": the fitting factor must be at least 1");
  }
}

void add_beams(const SeatSpec& spec, const IdMap& nodes, const IdMap& sections, const IdMap& materials, SeatModel& m) {
  IdMap ids("element");
  for (const BeamSpec& b : spec.beams) {
    const std::string owner = "element " + std::to_string(b.id);
    ids.add(b.id, m.nbeam, owner);
    const int i = nodes.at(b.node_i, owner), j = nodes.at(b.node_j, owner);
    if (i == j) fail(owner + ": both ends on node " + std::to_string(b.node_i));
    const int sec = sections.at(b.section, owner), mat = materials.at(b.material, owner);
    const Eigen::Vector3d p_i = m.node_p0_W[i] + b.offset_i_W, p_j = m.node_p0_W[j] + b.offset_j_W;
    const double length = (p_j - p_i).norm();
    if (!(length > 0.0)) fail(owner + ": zero length");
    const Eigen::Vector3d x = (p_j - p_i) / length;
    Eigen::Vector3d towards_ref;
    if (b.reference_node != 0) {
      towards_ref = m.node_p0_W[nodes.at(b.reference_node, owner + " reference")] - p_i;
    } else if (!b.reference_direction_W.isZero()) {
      towards_ref = b.reference_direction_W;
    } else {
      towards_ref = std::abs(x.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    }
    m.beam_id.push_back(b.id);
    m.beam_node.push_back({i, j});
    m.beam_section.push_back(sec);
    m.beam_material.push_back(mat);
    m.beam_R_WE0.push_back(element_frame(x, towards_ref, owner));
    m.beam_length0.push_back(length);
    m.beam_offset0_W.push_back({b.offset_i_W, b.offset_j_W});
    m.beam_release.push_back(release_basis(b.release_i, b.release_j));
    m.beam_frame_weight.push_back(frame_weight_i(b.release_i, b.release_j));
    if (m.beam_release.back().cols() >= 6) fail(owner + ": releases leave the element without stiffness");
    if (basic_response_is_linear(m.section[sec], m.material[mat], m.local_buckling))
      m.beam_elastic.push_back(elastic_basic(m.section[sec], m.material[mat], length, m.beam_release.back()));
    else
      m.beam_elastic.push_back(std::nullopt);
    validate_rupture(b.rupture, owner);
    m.beam_rupture.push_back(b.rupture);
    ++m.nbeam;
  }
  const auto breaks = [](const RuptureLaw& law) { return law.any(); };
  if (std::none_of(m.beam_rupture.begin(), m.beam_rupture.end(), breaks)) m.beam_rupture.clear();
}

void add_absorbers(const SeatSpec& spec, const IdMap& nodes, SeatModel& m) {
  IdMap ids("absorber");
  for (const AbsorberSpec& a : spec.absorbers) {
    const std::string owner = "absorber " + std::to_string(a.id);
    ids.add(a.id, m.nabsorber, owner);
    const int i = nodes.at(a.node_i, owner), j = nodes.at(a.node_j, owner);
    const double length = (m.node_p0_W[j] - m.node_p0_W[i]).norm();
    if (!(length > 0.0)) fail(owner + ": zero length");
    try {
      validate(a.law);
    } catch (const std::invalid_argument& e) {
      fail(owner + ": " + e.what());
    }
    m.absorber_id.push_back(a.id);
    m.absorber_node.push_back({i, j});
    m.absorber_length0.push_back(length);
    m.absorber_law.push_back(a.law);
    ++m.nabsorber;
  }
}

void add_supports(const SeatSpec& spec, const IdMap& nodes, SeatModel& m) {
  m.dof_code.assign(m.ndof(), DofCode::Free);
  m.dof_prescribed.assign(m.ndof(), Table1D{});
  std::vector<bool> supported(m.nnode, false);
  for (const SupportSpec& s : spec.supports) {
    const std::string owner = "support at node " + std::to_string(s.node);
    const int n = nodes.at(s.node, owner);
    if (supported[n]) fail(owner + ": node supported twice");
    supported[n] = true;
    for (int k = 0; k < 6; ++k) {
      m.dof_code[6 * n + k] = s.code[k];
      if (s.code[k] == DofCode::Prescribed) {
        if (s.prescribed[k].empty()) fail(owner + ": DoF " + std::to_string(k) + " is prescribed but has no table");
        m.dof_prescribed[6 * n + k] = s.prescribed[k];
      }
    }
  }
  // Rotations of nodes with no beam have no stiffness at all.
  std::vector<bool> has_beam(m.nnode, false);
  for (const auto& ends : m.beam_node) has_beam[ends[0]] = has_beam[ends[1]] = true;
  for (int n = 0; n < m.nnode; ++n)
    if (!has_beam[n])
      for (int k = 3; k < 6; ++k)
        if (m.dof_code[6 * n + k] == DofCode::Free) m.dof_code[6 * n + k] = DofCode::Fixed;
  for (int d = 0; d < m.ndof(); ++d)
    if (m.dof_code[d] == DofCode::Free) m.free_dof.push_back(d);
}

void add_masses(const SeatSpec& spec, const IdMap& nodes, SeatModel& m) {
  m.node_mass.assign(m.nnode, 0.0);
  m.node_rotary_inertia.assign(m.nnode, 0.0);
  if (spec.lump_element_mass) {
    for (int e = 0; e < m.nbeam; ++e) {
      const double mass = m.material[m.beam_material[e]].density * m.section[m.beam_section[e]].area * m.beam_length0[e];
      const double l = m.beam_length0[e];
      for (int end = 0; end < 2; ++end) {
        m.node_mass[m.beam_node[e][end]] += 0.5 * mass;
        // Rotary inertia of half an element about its node (ρAl/2·(l/2)²/3), the usual lumped
        // value that keeps rotational frequencies near the translational ones.
        m.node_rotary_inertia[m.beam_node[e][end]] += 0.5 * mass * l * l / 12.0;
      }
    }
  }
  for (const PointMassSpec& p : spec.masses) {
    const std::string owner = "mass at node " + std::to_string(p.node);
    const int n = nodes.at(p.node, owner);
    if (!(p.mass >= 0.0) || !(p.rotary_inertia >= 0.0)) fail(owner + ": mass and rotary inertia must be >= 0");
    m.node_mass[n] += p.mass;
    m.node_rotary_inertia[n] += p.rotary_inertia;
  }
}

}  // namespace

SeatModel build_seat_model(const SeatSpec& spec) {
  SeatModel m;
  if (spec.nodes.empty()) fail("seat: no nodes");
  if (!(spec.buckling_exponent > 0.0)) fail("seat: buckling_exponent must be positive");
  m.local_buckling = spec.local_buckling;
  m.buckling_exponent = spec.buckling_exponent;

  IdMap nodes("node");
  for (const NodeSpec& n : spec.nodes) {
    nodes.add(n.id, m.nnode++, "node " + std::to_string(n.id));
    if (!n.p_W.allFinite()) fail("node " + std::to_string(n.id) + ": position is not finite");
    m.node_id.push_back(n.id);
    m.node_p0_W.push_back(n.p_W);
  }
  IdMap sections("section"), materials("material");
  for (const SectionSpec& s : spec.sections) {
    sections.add(s.id, static_cast<int>(m.section.size()), "section " + std::to_string(s.id));
    if (s.section.points.empty() || !(s.section.area > 0.0))
      fail("section " + std::to_string(s.id) + ": no section points (use the section factories)");
    m.section.push_back(s.section);
    m.section_name.push_back(s.name);
  }
  for (const MaterialSpec& s : spec.materials) {
    materials.add(s.id, static_cast<int>(m.material.size()), "material " + std::to_string(s.id));
    if (!(s.material.E > 0.0) || !(s.material.G > 0.0))
      fail("material " + std::to_string(s.id) + ": E and G must be positive (use the material factories)");
    m.material.push_back(s.material);
    m.material_name.push_back(s.name);
  }
  add_beams(spec, nodes, sections, materials, m);
  add_absorbers(spec, nodes, m);
  if (m.nbeam == 0 && m.nabsorber == 0) fail("seat: no elements");
  add_supports(spec, nodes, m);
  add_masses(spec, nodes, m);
  for (const NodalLoadSpec& l : spec.loads) {
    const std::string owner = "load at node " + std::to_string(l.node);
    const int n = nodes.at(l.node, owner);
    if (l.dof < 0 || l.dof > 5) fail(owner + ": dof must be 0..5, got " + std::to_string(l.dof));
    if (l.value.empty()) fail(owner + ": empty load table");
    m.nodal_load.push_back({n, l.dof, l.value});
  }
  return m;
}

Eigen::Vector3d floor_warp_displacement(const Eigen::Vector3d& p_W, const Eigen::Vector3d& pivot_W,
                                        const Eigen::Vector3d& axis_W, double angle) {
  if (!(axis_W.norm() > 0.0)) throw std::invalid_argument("floor_warp_displacement: zero axis");
  const Eigen::Matrix3d R = rotation_from_vector(angle * axis_W.normalized());
  return R * (p_W - pivot_W) - (p_W - pivot_W);
}

Table1D ramp_table(double value, double t_begin, double t_end) {
  if (!(t_end > t_begin)) throw std::invalid_argument("ramp_table: t_end must exceed t_begin");
  return Table1D({t_begin, t_end}, {0.0, value}, Table1D::Outside::Hold);
}

}  // namespace sim::fe
