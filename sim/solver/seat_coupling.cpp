#include "sim/solver/seat_coupling.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "sim/core/error.h"
#include "sim/fe/static_solver.h"

namespace sim::solver {
namespace {

fe::Section make_section(const SectionSpec& s) {
  if (s.shape == "tube") return fe::round_tube(s.diameter, s.thickness);
  if (s.shape == "rect_tube") return fe::rectangular_tube(s.width, s.depth, s.thickness);
  if (s.shape == "round") return fe::solid_round(s.diameter);
  if (s.shape == "rect") return fe::solid_rectangle(s.width, s.depth);
  return fe::general_section(s.area, s.Iy, s.Iz, s.J, s.cy, s.cz);
}

fe::Material make_material(const MaterialSpec& m) {
  const double nu = m.E / (2.0 * m.G) - 1.0;
  if (!m.yield1) return fe::elastic_material(m.E, nu, m.density);
  // A bilinear material (no second yield) is a trilinear one whose second branch continues the first.
  const double tangent1 = m.tangent1.value_or(0.0);
  const double yield2 = m.yield2.value_or(*m.yield1 * 1e3);
  return fe::trilinear_material(m.E, nu, m.density, *m.yield1, tangent1, yield2, m.tangent2.value_or(tangent1));
}

// The rupture law of beam `beam` (element e of `material`), and its fittings into `fittings`.
fe::RuptureLaw rupture_law(const MaterialSpec& material, const ElementSpec& e, int beam,
                           std::vector<SeatCouplingModel::Fitting>& fittings) {
  fe::RuptureLaw law;
  if (material.rupture == "elongation") law.strain = material.allowables.elongation;
  if (material.rupture == "ultimate") law.stress = material.allowables.ultimate;
  for (int end = 0; end < 2; ++end) {
    if (!e.fitting[end]) continue;
    fittings.push_back({beam, end, e.id, *e.fitting[end]});
    if (e.fitting[end]->breaks) law.fitting[end] = fe::FittingLaw{e.fitting[end]->allowable_load, e.fitting[end]->fitting_factor};
  }
  return law;
}

fe::EndReleases releases(const std::string& codes) {
  fe::EndReleases r{};
  for (int k = 0; k < 6; ++k) r[k] = codes[k] == '1';
  return r;
}

// Axial stiffness EA/L of an element, the default elastic slope of an absorber replacing it.
double axial_stiffness(const SeatSpec& seat, const ElementSpec& e) {
  auto find_node = [&](int id) {
    for (const NodeSpec& n : seat.nodes)
      if (n.id == id) return n.p_SN;
    return Eigen::Vector3d(0, 0, 0);
  };
  double E = 0.0, A = 0.0;
  for (const MaterialSpec& m : seat.materials)
    if (m.name == e.material) E = m.E;
  for (const SectionSpec& s : seat.sections)
    if (s.name == e.section) A = make_section(s).area;
  return E * A / (find_node(e.node_i) - find_node(e.node_j)).norm();
}

// A dynamic seat needs mass on every free DoF. A node joined only by absorbers (which have no
// mass) or by beams without density has none: it needs a point mass, and its rotations, which a
// point mass does not give inertia, a beam or a support.
void check_masses(const fe::SeatModel& fe, const std::string& deck_file) {
  for (int d : fe.free_dof) {
    const int node = d / 6;
    const bool translation = d % 6 < 3;
    if ((translation ? fe.node_mass[node] : fe.node_rotary_inertia[node]) > 0.0) continue;
    const std::string id = std::to_string(fe.node_id[node]);
    throw InputError({deck_file}, "seat.nodes",
                     translation ? "coupling: dynamic needs mass at every free node; node " + id +
                                       " has none (its elements have no density, or it is joined by absorbers "
                                       "only): give it a 'mass'"
                                 : "coupling: dynamic needs rotary inertia on every free rotation; node " + id +
                                       " has none (no beam with density joins it): join it by a beam or fix its "
                                       "rotations in 'supports'");
  }
}

}  // namespace

SeatCouplingModel build_seat_coupling(const SeatSpec& seat, const std::string& deck_file) {
  fe::SeatSpec spec;
  for (const NodeSpec& n : seat.nodes) spec.nodes.push_back({n.id, n.p_SN});
  for (size_t i = 0; i < seat.sections.size(); ++i) {
    fe::Section section = make_section(seat.sections[i]);
    if (!seat.sections[i].local_buckling) section.buckling_diameter = 0.0;  // only where the deck asks for it
    spec.sections.push_back({static_cast<int>(i) + 1, seat.sections[i].name, section});
  }
  spec.local_buckling = true;
  for (size_t i = 0; i < seat.materials.size(); ++i)
    spec.materials.push_back({static_cast<int>(i) + 1, seat.materials[i].name, make_material(seat.materials[i])});
  auto index_of = [](const auto& list, const std::string& name) {
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return static_cast<int>(i) + 1;
    return 0;
  };
  std::set<int> absorber_elements;
  for (const AbsorberSpec& a : seat.absorbers) absorber_elements.insert(a.element);
  // SOM-TA's elastic elements (flag 1) get elastic twins of their material and section, added on
  // first use: the same E, G and density, no yield, no local buckling.
  std::map<std::string, int> elastic_material, elastic_section;
  auto elastic_twin = [](auto& list, std::map<std::string, int>& twins, const std::string& name, int original,
                         auto make) {
    if (auto it = twins.find(name); it != twins.end()) return it->second;
    auto twin = list[original - 1];
    make(twin);
    twin.id = static_cast<int>(list.size()) + 1;
    twin.name = name + " (elastic)";
    list.push_back(twin);
    return twins[name] = twin.id;
  };
  std::vector<SeatCouplingModel::BeamDesign> design;
  std::vector<SeatCouplingModel::Fitting> fittings;
  for (const ElementSpec& e : seat.elements) {
    if (absorber_elements.count(e.id)) continue;
    fe::BeamSpec b;
    b.id = e.id;
    b.node_i = e.node_i;
    b.node_j = e.node_j;
    b.section = index_of(seat.sections, e.section);
    b.material = index_of(seat.materials, e.material);
    if (e.elastic) {
      b.material = elastic_twin(spec.materials, elastic_material, e.material, b.material, [](fe::MaterialSpec& m) {
        m.material.yield1 = m.material.yield2 = std::numeric_limits<double>::infinity();
        m.material.tangent1 = m.material.tangent2 = 0.0;
      });
      b.section = elastic_twin(spec.sections, elastic_section, e.section, b.section,
                               [](fe::SectionSpec& s) { s.section.buckling_diameter = 0.0; });
    }
    const MaterialSpec& material = seat.materials[index_of(seat.materials, e.material) - 1];
    design.push_back({e.id, e.material, e.section, e.elastic || !material.yield1, material.allowables, material.yield1});
    b.reference_node = e.reference_node;
    b.release_i = releases(e.release_i);
    b.release_j = releases(e.release_j);
    b.rupture = rupture_law(material, e, static_cast<int>(spec.beams.size()), fittings);
    spec.beams.push_back(b);
  }
  for (const AbsorberSpec& a : seat.absorbers) {
    const ElementSpec* e = nullptr;
    for (const ElementSpec& el : seat.elements)
      if (el.id == a.element) e = &el;
    fe::AbsorberLaw law;
    law.stiffness = a.stiffness.value_or(axial_stiffness(seat, *e));
    if (a.type == "constant") {
      // Stroking at `load`, rising at stroke_hardening × the elastic slope (seat_coupling.h).
      const double slope = a.stroke_hardening * law.stiffness;
      law.crush_force = Table1D({0.0, 1.0}, {*a.load, *a.load + slope}, Table1D::Outside::Linear);
    } else {
      // The table gives the slope while stroking (the deck rejects stroke_hardening with a curve).
      law.crush_force = *a.curve;
    }
    // Bottoming (fe/absorber.h): beyond max_stroke the absorber is a solid link of slope k.
    if (a.max_stroke) law.max_stroke = *a.max_stroke;
    spec.absorbers.push_back({a.element, e->node_i, e->node_j, law});
  }
  double warp_time = 0.0;
  for (const SupportSpec& s : seat.supports) {
    fe::SupportSpec out;
    out.node = s.node;
    const bool warps = s.displacement.norm() > 0.0 || s.rotation.norm() > 0.0;
    for (int k = 0; k < 6; ++k) {
      const double target = k < 3 ? s.displacement[k] : s.rotation[k - 3];
      if (s.fixed[k] == '0') {
        out.code[k] = fe::DofCode::Free;
      } else if (target != 0.0) {
        out.code[k] = fe::DofCode::Prescribed;
        out.prescribed[k] = Table1D({0.0, s.warp_duration}, {0.0, target}, Table1D::Outside::Hold);
      } else {
        out.code[k] = fe::DofCode::Fixed;
      }
    }
    if (warps) warp_time = std::max(warp_time, s.warp_duration);
    spec.supports.push_back(out);
  }
  for (const NodeSpec& n : seat.nodes)
    if (n.mass > 0.0) spec.masses.push_back({n.id, n.mass, 0.0});
  // Applied loads against the run's time; the seat's clock runs warp_time ahead (the warp comes first).
  for (const SeatLoadSpec& l : seat.loads) {
    std::vector<double> t = l.value.x();
    for (double& ti : t) ti += warp_time;
    spec.loads.push_back({l.node, l.dof, Table1D(std::move(t), l.value.y(), Table1D::Outside::Hold)});
  }
  SeatCouplingModel m;
  try {
    m.fe = fe::build_seat_model(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError({deck_file}, "seat", e.what());
  }
  m.warp_time = warp_time;
  m.extrapolate = seat.solve_start == "extrapolated";
  m.dynamic = seat.coupling == "dynamic";
  m.mass_damping = seat.mass_damping;
  if (m.dynamic) check_masses(m.fe, deck_file);
  if (const auto& sc = seat.static_collapse) {
    SeatCouplingModel::StaticCollapse c;
    c.reference_load = fe::zero_load(m.fe);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (const StaticCollapseSpec::Load& l : sc->loads) {
      c.reference_load(6 * m.fe.node_index(l.node) + l.dof) += l.value;
      (l.dof < 3 ? force(l.dof) : moment(l.dof - 3)) += l.value;
    }
    // A reference of moments only has a moment for its load (a force resultant of 0 said nothing).
    const bool moments_only = force.norm() == 0.0;
    c.reference_resultant = moments_only ? moment.norm() : force.norm();
    c.reference_unit = moments_only ? "N*m" : "N";
    c.control_dof = 6 * m.fe.node_index(sc->control_node) + sc->control_dof;
    if (m.fe.dof_code[c.control_dof] != fe::DofCode::Free)
      throw InputError({deck_file}, "seat.static_collapse.node",
                       "node " + std::to_string(sc->control_node) + " is supported along that axis; drive a free DoF");
    c.control = "node " + std::to_string(sc->control_node) + " " + std::string(1, "xyz"[sc->control_dof]);
    c.targets = {sc->to};
    c.targets.insert(c.targets.end(), sc->then_to.begin(), sc->then_to.end());
    c.steps = sc->steps;
    m.static_collapse = c;
  }
  for (const NodeSpec& n : seat.nodes)
    if (n.record) m.recorded_node.push_back(m.fe.node_index(n.id));
  for (const SupportSpec& s : seat.supports) {
    m.support_id.push_back(s.node);
    m.support_node.push_back(m.fe.node_index(s.node));
    m.support_allowable.push_back(s.allowable);
  }
  m.beam_design = std::move(design);
  m.fittings = std::move(fittings);
  if (const auto& ps = seat.permanent_set) {
    for (const PermanentSetSpec::Point& p : ps->points) m.permanent_set.push_back({p, m.fe.node_index(p.node)});
    m.unload_steps = ps->unload_steps;
  }
  return m;
}

void apply_floor_warp(const SeatCouplingModel& m, fe::SeatState& s, int steps) {
  if (m.warp_time <= 0.0) return;
  const Eigen::VectorXd none = fe::zero_load(m.fe);
  for (int k = 1; k <= steps; ++k) fe::solve_equilibrium(m.fe, s, m.warp_time * k / steps, none);
}

}  // namespace sim::solver
