#include "sim/solver/recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"
#include "sim/multibody/accelerometer.h"
#include "sim/multibody/energy.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/restraint/somta_restraint.h"
#include "sim/solver/belt_position.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/multi_belt.h"
#include "sim/solver/output_points.h"
#include "sim/solver/seat_pan.h"

namespace sim::solver {
namespace {

using Eigen::Vector3d;
using Reader = std::function<double(const Model&, const State&)>;

const char* kAxes[] = {"x", "y", "z"};

// The force and moment the mount segment exerts on the other side, in the cell axes (J211 signs
// when z points from the joint into the mount). RNEA's f[child] is the force of the parent on
// the child about the child's origin (the joint centre), in child axes.
std::pair<Vector3d, Vector3d> load_cell(const State& s, const LoadCellModel& c) {
  const mb::Force& f = s.data.f[c.joint_body];
  // In W: force of the parent on the child.
  const Eigen::Matrix3d& R_WC = s.data.X_WB[c.joint_body].R();
  Vector3d F_W = R_WC * f.lin(), M_W = R_WC * f.ang();
  if (c.mount_is_child) F_W = -F_W, M_W = -M_W;  // the child (mount) acts on the parent
  const Eigen::Matrix3d R_WL = s.data.X_WB[c.mount_body].R() * c.R_BL;
  return {R_WL.transpose() * F_W, R_WL.transpose() * M_W};
}

// The signed gap g = −δ of a contact's closest points (m: > 0 apart, < 0 in contact), the gap
// ImpactTracker sees. NaN where the pair has no closest point (ContactPoint::in_range false: off a
// finite plane's edge, behind it, or two ellipsoids beyond their bounding spheres): a value there
// would be a distance to nothing the body can hit.
double impact_gap(const ContactResult& r) {
  return r.point.in_range ? -r.point.penetration : std::numeric_limits<double>::quiet_NaN();
}

// ġ = −δ̇ = n·(v_A(C) − v_B(C)) (m/s, < 0 approaching), NaN where impact_gap is: −ġ at the
// sign change is the approach speed SOM-TA prints.
double impact_gap_rate(const ContactResult& r) {
  if (!r.point.in_range) return std::numeric_limits<double>::quiet_NaN();
  return -contact::contact_velocity(r.point, r.a, r.b).penetration_rate;
}

// airbag.<name>.{pressure (gauge), volume, mass, temperature, inflow, outflow, force}: the gas as
// the evaluation saw it (on its committed adiabat at the free volume) and the flows at that state.
template <class Add>
void add_airbag_channels(const Model& m, size_t k, const Add& add) {
  const std::string c = "airbag." + m.airbags[k].name, group = "airbag_" + m.airbags[k].name;
  const auto flows = [k](const Model& m, const State& s) {
    const AirbagResult& r = s.airbag_result[k];
    return airbag::flows_at(m.airbags[k].gas, s.airbag[k], r.gas, s.mb.t, r.free_volume);
  };
  add(c + ".pressure", "Pa", group, "stress",
      [k](const Model& m, const State& s) { return s.airbag_result[k].pressure - m.airbags[k].gas.gas.p_ambient; });
  add(c + ".volume", "m^3", group, "volume", [k](const Model&, const State& s) { return s.airbag_result[k].gas.volume; });
  add(c + ".mass", "kg", group, "mass", [k](const Model&, const State& s) { return s.airbag_result[k].gas.mass; });
  add(c + ".temperature", "K", group, "temperature",
      [k](const Model& m, const State& s) { return airbag::temperature(m.airbags[k].gas.gas, s.airbag_result[k].gas); });
  add(c + ".inflow", "kg/s", group, "mass flow", [flows](const Model& m, const State& s) { return flows(m, s).inflow; });
  add(c + ".outflow", "kg/s", group, "mass flow", [flows](const Model& m, const State& s) { return flows(m, s).outflow(); });
  add(c + ".force", "N", group, "force", [k](const Model&, const State& s) { return s.airbag_result[k].force; });
  // The first law's terms (docs/airbag.md): internal energy, and what came in, went out and was lost
  // since deployment, committed at the last accepted step.
  add(c + ".energy", "J", group, "energy", [k](const Model&, const State& s) { return s.airbag_result[k].gas.energy; });
  add(c + ".enthalpy_in", "J", group, "energy", [k](const Model&, const State& s) { return s.airbag[k].enthalpy_in; });
  add(c + ".enthalpy_out", "J", group, "energy", [k](const Model&, const State& s) { return s.airbag[k].enthalpy_out; });
  add(c + ".heat_lost", "J", group, "energy", [k](const Model&, const State& s) { return s.airbag[k].heat_lost; });
}

// The Wayne State bag's airbag.<name>.*: its state at the last accepted step (radius until contact,
// half gap A1, flat length H, gauge pressure, volume, gas mass, mean flows of the step, column
// travel and α), F_T and what the airbag plane passed to the occupant at the evaluation.
template <class Add>
void add_wsu_airbag_channels(const Model& m, size_t k, const Add& add) {
  const std::string c = "airbag." + m.wsu_airbags[k].name, group = "airbag_" + m.wsu_airbags[k].name;
  using airbag::WsuBagState;
  const auto bag = [k](const State& s) -> const WsuBagState& { return s.wsu_airbag[k]; };
  const auto params = [k](const Model& m) -> const airbag::WsuAirbagParams& { return m.wsu_airbags[k].params; };
  add(c + ".radius", "m", group, "length", [bag](const Model&, const State& s) { return airbag::wsu_radius(bag(s)); });
  add(c + ".half_gap", "m", group, "length", [bag](const Model&, const State& s) {
    return bag(s).t_contact < 0.0 ? bag(s).free.R : bag(s).A1;  // A1 = R until contact
  });
  add(c + ".flat_length", "m", group, "length", [bag](const Model&, const State& s) { return bag(s).contacted.H; });
  add(c + ".pressure", "Pa", group, "stress", [bag](const Model&, const State& s) { return airbag::wsu_gauge_pressure(bag(s)); });
  add(c + ".volume", "m^3", group, "volume",
      [bag, params](const Model& m, const State& s) { return airbag::wsu_volume(params(m), bag(s)); });
  add(c + ".mass", "kg", group, "mass", [bag, params](const Model& m, const State& s) { return airbag::wsu_mass(params(m), bag(s)); });
  add(c + ".inflow", "kg/s", group, "mass flow", [bag](const Model&, const State& s) { return bag(s).inflow; });
  add(c + ".outflow", "kg/s", group, "mass flow", [bag](const Model&, const State& s) { return bag(s).outflow; });
  add(c + ".bag_force", "N", group, "force", [k](const Model&, const State& s) { return s.wsu_airbag_result[k].bag_force; });
  add(c + ".force", "N", group, "force", [k](const Model&, const State& s) { return s.wsu_airbag_result[k].force; });
  add(c + ".column_travel", "m", group, "length", [bag](const Model&, const State& s) { return bag(s).travel; });
  add(c + ".alpha", "1", group, "dimensionless", [bag](const Model&, const State& s) { return bag(s).alpha; });
}

}  // namespace

Recorder::Recorder(const Model& m, Recording& r) : recording_(r) {
  auto add = [&](std::string name, const std::string& unit, const std::string& group, const std::string& quantity, Reader fn) {
    r.add_channel(std::move(name), unit, group, quantity);
    readers_.push_back(std::move(fn));
  };
  for (int i = 0; i < 3; ++i) {
    add(std::string("sled.accel.") + kAxes[i], "m/s^2", "sled", "acceleration",
        [i](const Model&, const State& s) { return s.sled.a_WSo_S[i]; });
    add(std::string("sled.velocity.") + kAxes[i], "m/s", "sled", "velocity",
        [i](const Model&, const State& s) { return (s.sled.R_WS.transpose() * s.sled.v_WSo_W)[i]; });
    add(std::string("sled.position.") + kAxes[i], "m", "sled", "length",
        [i](const Model& m, const State& s) { return m.pulse.displacement_S0(s.mb.t)[i]; });
  }
  for (const OccupantModel& occ : m.occupants) {
    for (const AccelerometerModel& a : occ.accelerometers) {
      const std::string group = occ.name + "_accel";
      for (int i = 0; i < 3; ++i)
        add(a.channel + ".accel." + kAxes[i], "m/s^2", group, "acceleration", [a, i](const Model& m, const State& s) {
          return (a.R_BG.transpose() * mb::accelerometer(m.tree, s.data, a.body, a.p_BA).specific_B)[i];
        });
      add(a.channel + ".accel.res", "m/s^2", group, "acceleration", [a](const Model& m, const State& s) {
        return mb::accelerometer(m.tree, s.data, a.body, a.p_BA).specific_resultant;
      });
      for (int i = 0; i < 3; ++i)
        add(a.channel + ".position." + kAxes[i], "m", occ.name + "_kinematics", "length", [a, i](const Model&, const State& s) {
          const Vector3d p_W = mb::point_position_W(s.data, a.body, a.p_BA);
          return (s.sled.R_WS.transpose() * (p_W - s.sled.p_WSo_W))[i];
        });
    }
    if (occ.seat_pan)  // the seat-pan accelerometer's place; seat_pan.h forms its acceleration after the run
      for (int i = 0; i < 3; ++i)
        add(occ.name + ".seat_pan.position." + kAxes[i], "m", occ.name + "_kinematics", "length",
            [o = static_cast<size_t>(&occ - m.occupants.data()), i](const Model& m, const State& s) {
              return seat_pan_position_S(m, s, m.occupants[o])[i];
            });
    for (const OutputPointModel& point : occ.output_points) {
      const struct {
        bool wanted;
        const char* name;
        const char* unit;
        const char* quantity;
        Vector3d PointMotion::*member;
      } kinds[] = {{point.position, "position", "m", "length", &PointMotion::position},
                   {point.velocity, "velocity", "m/s", "velocity", &PointMotion::velocity},
                   {point.acceleration, "accel", "m/s^2", "acceleration", &PointMotion::acceleration}};
      for (const auto& kind : kinds)
        for (int i = 0; kind.wanted && i < 3; ++i)
          add(point.channel + "." + kind.name + "." + kAxes[i], kind.unit, occ.name + "_points", kind.quantity,
              [point, member = kind.member, i](const Model&, const State& s) { return (point_motion(s, point).*member)[i]; });
    }
    for (size_t k = 0; k < m.resistances.size(); ++k) {  // SOM-TA 4.4.2.3: the 2-D spine and neck beams' loads
      const JointResistanceModel& r = m.resistances[k];
      if (!r.arc_beam || r.body < occ.first_body || r.body >= occ.first_body + occ.nbody) continue;
      add(r.joint + ".force.axial", "N", occ.name + "_loads", "force", [k](const Model& m, const State& s) {
        return coordinate_load(m.resistances[k], s.resistance[k], 1, s.mb.q, s.mb.v);
      });
      add(r.joint + ".moment.bending", "N*m", occ.name + "_loads", "moment", [k](const Model& m, const State& s) {
        return coordinate_load(m.resistances[k], s.resistance[k], 0, s.mb.q, s.mb.v);
      });
    }
    for (const LoadCellModel& c : occ.load_cells) {
      const std::string group = occ.name + "_loads";
      for (int i = 0; i < 3; ++i) {
        add(c.channel + ".force." + kAxes[i], "N", group, "force",
            [c, i](const Model&, const State& s) { return load_cell(s, c).first[i]; });
        add(c.channel + ".moment." + kAxes[i], "N*m", group, "moment",
            [c, i](const Model&, const State& s) { return load_cell(s, c).second[i]; });
      }
    }
  }
  for (size_t k = 0; k < m.airbags.size(); ++k) add_airbag_channels(m, k, add);
  for (size_t k = 0; k < m.springs.size(); ++k) {  // discrete springs (discrete_spring.h)
    const std::string prefix = "spring." + m.springs[k].name;
    add(prefix + ".force", "N", "springs", "force", [k](const Model&, const State& s) { return s.spring_result[k].force; });
    add(prefix + ".deformation", "m", "springs", "length",
        [k](const Model&, const State& s) { return s.spring_result[k].deformation; });
  }
  for (size_t k = 0; k < m.wsu_airbags.size(); ++k) add_wsu_airbag_channels(m, k, add);
  for (size_t k = 0; k < m.contacts.size(); ++k) {
    const ContactModel& c = m.contacts[k];
    const std::string group = m.occupants[m.ellipsoids[c.ellipsoid].occupant].name + "_contacts";
    add(c.channel + ".force", "N", group, "force", [k](const Model&, const State& s) { return s.contact_result[k].force.normal; });
    add(c.channel + ".penetration", "m", group, "length", [k](const Model&, const State& s) {
      const contact::ContactPoint& p = s.contact_result[k].point;
      return p.touching() ? p.penetration : 0.0;
    });
    if (!c.predict_impact) continue;
    // Impact prediction (SOM-TA 4.4.1): the history the first-contact time and speed come from.
    add(c.channel + ".gap", "m", group, "length", [k](const Model&, const State& s) { return impact_gap(s.contact_result[k]); });
    add(c.channel + ".gap_rate", "m/s", group, "velocity",
        [k](const Model&, const State& s) { return impact_gap_rate(s.contact_result[k]); });
  }
  for (size_t k = 0; k < m.break_overs.size(); ++k) {  // seat backs in front that break over (break_over.h)
    const std::string prefix = "seat_in_front." + m.break_overs[k].name;
    add(prefix + ".moment", "N*m", "seat_in_front", "moment", [k](const Model&, const State& s) { return s.break_over_moment[k]; });
    add(prefix + ".angle", "rad", "seat_in_front", "angle", [k](const Model&, const State& s) { return s.break_over_angle[k]; });
  }
  for (size_t k = 0; k < m.belts.size(); ++k) {
    const BeltModel& b = m.belts[k];
    const std::string prefix = "belt." + b.name;
    add(prefix + ".lap.force", "N", "belts", "force", [k](const Model&, const State& s) { return s.belt_result[k].lap.tension; });
    add(prefix + ".lap.strain", "1", "belts", "dimensionless", [k](const Model&, const State& s) { return s.belt_result[k].lap.strain; });
    const std::vector<std::string>& straps = b.straps;
    for (size_t j = 0; j < straps.size(); ++j) {
      add(prefix + "." + straps[j] + ".force", "N", "belts", "force", [k, j](const Model&, const State& s) {
        return j < s.belt_result[k].shoulders.size() ? s.belt_result[k].shoulders[j].tension : 0.0;
      });
      add(prefix + "." + straps[j] + ".strain", "1", "belts", "dimensionless", [k, j](const Model&, const State& s) {
        return j < s.belt_result[k].shoulders.size() ? s.belt_result[k].shoulders[j].strain : 0.0;
      });
      if (strap_zone(m, static_cast<int>(k), static_cast<int>(j)))
        add(prefix + "." + straps[j] + ".shoulder_margin", "m", "belts", "length",
            [k, j](const Model& m, const State& s) { return strap_shoulder_margin(m, s, static_cast<int>(k), static_cast<int>(j)); });
    }
    if (lap_zone(m, static_cast<int>(k)))
      add(prefix + ".lap.pelvis_margin", "m", "belts", "length",
          [k](const Model& m, const State& s) { return lap_pelvis_margin(m, s, static_cast<int>(k)); });
    add(prefix + ".lap.pelvis_angle", "rad", "belts", "angle",
        [k](const Model& m, const State& s) { return lap_pelvis_angle(m, s, static_cast<int>(k)); });
  }
  for (size_t k = 0; k < m.multi_belts.size(); ++k) {  // per segment (1-based) and junction; the retractor
    const MultiBeltModel& b = m.multi_belts[k];
    const std::string prefix = "belt." + b.name;
    for (int i = 0; i < b.belt.nsegment(); ++i) {
      const std::string seg = prefix + ".segment" + std::to_string(i + 1);
      add(seg + ".force", "N", "belts", "force", [k, i](const Model&, const State& s) { return s.multi_belt_result[k].force[i]; });
      add(seg + ".strain", "1", "belts", "dimensionless", [k, i](const Model&, const State& s) { return s.multi_belt_result[k].strain[i]; });
      if (i > 0)  // material moved from segment i into segment i + 1 through their junction
        add(prefix + ".junction" + std::to_string(i) + ".slip", "m", "belts", "length",
            [k, i](const Model&, const State& s) { return s.multi_belt_result[k].slip[i]; });
    }
    add(prefix + ".payout", "m", "belts", "length", [k](const Model&, const State& s) { return s.multi_belt_result[k].payout; });
    add(prefix + ".locked", "1", "belts", "dimensionless",
        [k](const Model&, const State& s) { return s.multi_belt_result[k].locked ? 1.0 : 0.0; });
  }
  if (m.seat) {
    const fe::SeatModel& fe = m.seat->fe;
    for (size_t k = 0; k < m.seat->support_node.size(); ++k) {
      const int node = m.seat->support_node[k];
      const std::string prefix = "seat.reaction.n" + std::to_string(m.seat->support_id[k]);
      for (int i = 0; i < 6; ++i)
        add(prefix + (i < 3 ? ".force." : ".moment.") + kAxes[i % 3], i < 3 ? "N" : "N*m", "seat_reactions",
            i < 3 ? "force" : "moment",
            [node, i](const Model& m, const State& s) { return fe::support_reaction(m.seat->fe, *s.seat, node)[i]; });
    }
    // A fitting's load (the element's end force, magnitude) and the ruptures so far: a seat that
    // breaks shows it in its channels, the count stepping at each rupture.
    for (const SeatCouplingModel::Fitting& f : m.seat->fittings)
      add("seat.fitting.e" + std::to_string(f.element) + "." + (f.end == 0 ? "i" : "j") + ".force", "N", "seat", "force",
          [f](const Model&, const State& s) {
            const fe::BeamResult& r = s.seat->beam_result[f.beam];  // zero once the beam broke
            return (f.end == 0 ? r.end_i_E : r.end_j_E).head<3>().norm();
          });
    if (!fe.beam_rupture.empty())
      add("seat.ruptures", "1", "seat", "dimensionless",
          [](const Model&, const State& s) { return static_cast<double>(s.seat->ruptures.size()); });
    for (int node : m.seat->recorded_node)
      for (int i = 0; i < 3; ++i)
        add("seat.node.n" + std::to_string(fe.node_id[node]) + ".displacement." + kAxes[i], "m", "seat", "length",
            [node, i](const Model&, const State& s) { return s.seat->node_u_W[node](i); });
    for (int a = 0; a < fe.nabsorber; ++a) {
      const std::string prefix = "seat.absorber.e" + std::to_string(fe.absorber_id[a]);
      add(prefix + ".stroke", "m", "seat", "length", [a](const Model&, const State& s) { return fe::absorber_stroke(*s.seat, a); });
      add(prefix + ".force", "N", "seat", "force", [a](const Model&, const State& s) { return fe::absorber_force(*s.seat, a); });
      add(prefix + ".bottomed", "1", "seat", "dimensionless",
          [a](const Model& m, const State& s) { return fe::absorber_bottomed(m.seat->fe, *s.seat, a) ? 1.0 : 0.0; });
    }
    if (const auto& c = m.seat->static_collapse) {  // the load path of a static analysis
      add("seat.static.load_factor", "1", "seat", "dimensionless", [](const Model&, const State& s) { return s.static_load_factor; });
      const bool moment = c->reference_unit == "N*m";
      add("seat.static.load", moment ? "N*m" : "N", "seat", moment ? "moment" : "force",
          [](const Model& m, const State& s) { return s.static_load_factor * m.seat->static_collapse->reference_resultant; });
      add("seat.static.displacement", "m", "seat", "length", [dof = c->control_dof](const Model& m, const State& s) {
        return fe::dof_value(m.seat->fe, *s.seat, dof);
      });
    }
  }
  add("energy.kinetic", "J", "energy", "energy", [](const Model& m, const State& s) { return mb::kinetic_energy(m.tree, s.data); });
  add("energy.potential", "J", "energy", "energy",
      [](const Model& m, const State& s) { return mb::gravity_potential(m.tree, s.data); });
  add("energy.external_work", "J", "energy", "energy", [](const Model&, const State& s) { return s.work_external; });
  add("energy.balance_error", "J", "energy", "energy", [](const Model& m, const State& s) {
    return mechanical_energy(m, s) - s.energy0 - s.work_external;
  });

  SceneInfo& scene = r.scene;
  scene.title = m.title;
  scene.deck_units = m.deck_units;
  for (const OccupantModel& occ : m.occupants) scene.occupants.push_back({occ.name, occ.model_name, occ.mass});
  scene.meshes = m.scene_meshes;
  scene.views = m.output.views;
  scene.strip_times = m.output.strip_times;
  scene.animation_time_scale = m.output.animation_time_scale;
}

void Recorder::sample(const Model& m, const State& s) {
  recording_.time.push_back(s.mb.t);
  for (size_t i = 0; i < readers_.size(); ++i) recording_.channels[i].values.push_back(readers_[i](m, s));
}

namespace {

// Bag k as drawn (snapshot.h): unfolded from its mount by the cube root of the share of its free
// volume the gas fills (1 once taut), cut by the base of each cap an occupant takes; the base
// passes through the occupant's deepest point in the bag, p_WA (bag_geometry.h; the pair's A is the
// occupant).
SnapAirbag snap_airbag(const Model& m, const State& s, size_t k) {
  const AirbagResult& r = s.airbag_result[k];
  SnapAirbag out;
  out.name = m.airbags[k].name;
  out.R_WB = r.R_WB;
  out.semi_axes = m.airbags[k].shape.semi_axes;
  out.scale = s.airbag[k].deployed && r.free_volume > 0.0 ? std::min(1.0, std::cbrt(r.gas.volume / r.free_volume)) : 0.0;
  // A belt's bag unfolds out of the belt; one on the sled or the ground where it stands (its
  // frame's origin is no point of the bag's housing).
  const Eigen::Vector3d mount = m.airbags[k].belt >= 0 ? r.p_WM : r.p_WO;
  out.p_WO = mount + out.scale * (r.p_WO - mount);
  for (const airbag::BagContact& c : r.contact)
    if (c.touching()) out.planes.push_back({c.point.n_W, c.point.n_W.dot(c.point.p_WA)});
  return out;
}

}  // namespace

void Recorder::snapshot(const Model& m, const State& s, bool print, bool film) {
  if (!print && !film) return;
  Snapshot snap;
  snap.time = s.mb.t;
  snap.R_WS = s.sled.R_WS;
  snap.p_WS = s.sled.p_WSo_W;
  for (size_t o = 0; o < m.occupants.size(); ++o) {
    const OccupantModel& occ = m.occupants[o];
    for (int i = 0; i < occ.nbody; ++i) {
      const int b = occ.first_body + i;
      const mb::Transform& X_WB = s.data.X_WB[b];
      const int parent = m.tree.body_parent[b];
      snap.bodies.push_back({static_cast<int>(o), occ.segment[i],
                             parent,  // snapshot bodies are in tree order
                             X_WB.R() * m.tree.body_inertia[b].mass_centre() + X_WB.p(), X_WB.R() * occ.R_BG[i], X_WB.p()});
    }
  }
  for (size_t i = 0; i < m.ellipsoids.size(); ++i) {
    const EllipsoidModel& e = m.ellipsoids[i];
    const contact::Ellipsoid& w = s.ellipsoid_W[i];
    snap.ellipsoids.push_back({e.occupant, e.segment, e.name.substr(m.occupants[e.occupant].name.size() + 1), e.region,
                               w.p_WE, w.R_WE, w.semi_axes});
  }
  for (size_t k = 0; k < m.belts.size(); ++k) {
    const auto lines = restraint::SomtaRestraint::polylines(s.belt[k]);
    const restraint::SomtaRestraintOutput& out = s.belt_result[k];
    for (size_t j = 0; j < lines.size(); ++j) {
      const double force = j == 0 ? out.lap.tension : (j - 1 < out.shoulders.size() ? out.shoulders[j - 1].tension : 0.0);
      snap.belts.push_back({m.belts[k].name + (j == 0 ? ".lap" : ".shoulder"), lines[j], force, m.belts[k].width});
    }
  }
  for (size_t k = 0; k < m.multi_belts.size(); ++k) {  // each segment a straight ribbon
    const std::vector<Eigen::Vector3d> path = multi_belt_path_W(m, s, k);
    const restraint::SegmentBelt::Output& out = s.multi_belt_result[k];
    for (size_t i = 0; i + 1 < path.size(); ++i)
      snap.belts.push_back({m.multi_belts[k].name + ".segment" + std::to_string(i + 1), {path[i], path[i + 1]},
                            i < out.force.size() ? out.force[i] : 0.0, m.multi_belts[k].width});
  }
  for (size_t k = 0; k < m.springs.size() && s.belts_active; ++k) {  // drawn as a narrow strap
    const SpringResult& r = s.spring_result[k];
    snap.belts.push_back({"spring." + m.springs[k].name, {r.p_W[0], r.p_W[1]}, r.force, 0.02});
  }
  for (size_t i = 0; i < m.surfaces.size(); ++i) {
    const SurfaceModel& f = m.surfaces[i];
    if (f.plane_F || f.quad) {
      const contact::FinitePlane& p = s.plane_W[i];
      SnapSurface out;
      out.name = f.name;
      out.kind = f.kind;
      // Drawn at the rigid base (a cushion's contact face is `thickness` above it).
      const Vector3d base = p.p_WO - f.thickness * p.n_W;
      out.corners_W[0] = base + p.e1_W;
      out.corners_W[1] = base;
      out.corners_W[2] = base + p.e2_W;
      out.corners_W[3] = base + p.e1_W + p.e2_W;
      snap.surfaces.push_back(out);
    } else {
      const FramePose X = attachment_pose(s, f.attached);
      snap.meshes.push_back({f.mesh, X.R_WF, X.point_W(f.p_FM)});
    }
  }
  if (m.seat) {
    snap.beams = fe::snapshot_beams(m.seat->fe, *s.seat, s.sled.R_WS, s.sled.p_WSo_W);
    for (size_t e = 0; e < m.seat->beam_design.size(); ++e)  // beams first, in fe order, then absorbers
      snap.beams[e].yield_allowable = m.seat->beam_design[e].allowables.yield.value_or(0.0);
  }
  for (size_t k = 0; k < m.contacts.size(); ++k) {
    const ContactResult& c = s.contact_result[k];
    if (c.force.normal > 0.0) snap.forces.push_back({m.contacts[k].channel, c.force.p_WC, c.force.f_A_W});
  }
  for (size_t k = 0; k < m.airbags.size(); ++k) {  // the bags' pushes, for the force arrows
    const AirbagResult& r = s.airbag_result[k];
    for (size_t i = 0; i < r.f_W.size(); ++i)
      if (!r.f_W[i].isZero())
        snap.forces.push_back({"airbag." + m.airbags[k].name + "/" + m.ellipsoids[m.airbags[k].ellipsoids[i]].name,
                               r.contact[i].point.p_WC(), r.f_W[i]});
  }
  for (size_t k = 0; k < m.wsu_airbags.size(); ++k) {  // the airbag plane's pushes
    const WsuAirbagResult& r = s.wsu_airbag_result[k];
    for (size_t i = 0; i < r.f_W.size(); ++i)
      if (!r.f_W[i].isZero())
        snap.forces.push_back({"airbag." + m.wsu_airbags[k].name + "/" + m.ellipsoids[m.wsu_airbags[k].ellipsoids[i]].name,
                               r.p_W[i], r.f_W[i]});
  }
  for (size_t k = 0; k < m.airbags.size(); ++k) snap.airbags.push_back(snap_airbag(m, s, k));
  if (print && film) recording_.film_snapshots.push_back(snap);
  else if (film) recording_.film_snapshots.push_back(std::move(snap));
  if (print) recording_.snapshots.push_back(std::move(snap));
}

}  // namespace sim::solver
