#include "sim/solver/build_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "sim/core/number_text.h"
#include "sim/pulse/standard_pulse.h"
#include "sim/solver/criteria_roles.h"
#include "sim/solver/occupant_builder.h"
#include "sim/solver/requirements_model.h"
#include "sim/solver/seat_in_front.h"

namespace sim::solver {
namespace {

using Eigen::Vector3d;

SurfaceKind kind_of(const std::string& k) {
  if (k == "cushion") return SurfaceKind::Cushion;
  if (k == "floor") return SurfaceKind::Floor;
  if (k == "footrest") return SurfaceKind::Footrest;
  if (k == "headrest") return SurfaceKind::Headrest;
  if (k == "seat_in_front") return SurfaceKind::SeatInFront;
  return SurfaceKind::Plane;
}

SurfaceModel rigid_plane(std::string name, const contact::FinitePlane& plane) {
  SurfaceModel s;
  s.name = std::move(name);
  s.kind = SurfaceKind::Cushion;
  s.plane_F = plane;
  return s;
}

// The rigid seat option (SOM-TA): each place's pan and back as planes in S.
void add_rigid_seat(const SeatSpec& seat, Model& m) {
  for (const RigidPlaceSpec& r : seat.places) {
    const double y0 = r.center_y, hw = 0.5 * r.width;
    auto pan_z = [&](double x) { return r.pan_height + x * std::tan(r.pan_angle); };  // SOM-TA eq. 37
    const double x0 = r.back_x, x1 = r.back_x + r.pan_depth;
    const Vector3d P1(x0, y0 - hw, pan_z(x0)), P2(x1, y0 - hw, pan_z(x1)), P3(x1, y0 + hw, pan_z(x1));
    const std::string n = std::to_string(r.place);
    m.surfaces.push_back(rigid_plane("seat_pan_" + n, contact::FinitePlane::from_corners(P1, P2, P3)));
    const Vector3d up(-std::sin(r.back_angle), 0.0, std::cos(r.back_angle));
    const Vector3d B1(x0, y0 + hw, pan_z(x0)), B2 = B1 + r.back_height * up, B3 = B2 - Vector3d(0, r.width, 0);
    m.surfaces.push_back(rigid_plane("seat_back_" + n, contact::FinitePlane::from_corners(B1, B2, B3)));
  }
}

// The seat-pan accelerometer under an occupant: its FE node, or the middle of its rigid place's pan
// (the sled at that point); none without a seat, or on an FE seat without a seat_pan_node.
std::optional<SeatPanModel> seat_pan(const DeckSpec& deck, const OccupantSpec& o, const Model& m) {
  if (o.seat_pan_node && m.seat) return SeatPanModel{m.seat->fe.node_index(*o.seat_pan_node), Vector3d::Zero()};
  if (!m.rigid_seat) return std::nullopt;
  for (const RigidPlaceSpec& r : deck.seat.places)
    if (r.place == o.place) {
      const double x = r.back_x + 0.5 * r.pan_depth;
      return SeatPanModel{-1, Vector3d(x, r.center_y, r.pan_height + x * std::tan(r.pan_angle))};
    }
  return std::nullopt;
}

void add_surface(const SurfaceSpec& s, Model& m) {
  SurfaceModel out;
  out.name = s.name;
  out.kind = kind_of(s.kind);
  out.attached.to = s.attached_to == "ground" ? Attachment::To::Ground : Attachment::To::Sled;
  out.thickness = s.thickness;
  out.overhang = s.overhang;
  if (!s.seat_nodes.empty()) {
    // P1..P4 consecutive -> the bilinear quad (r0, r1, f0, f1) = (P1, P2, P4, P3).
    const fe::SeatModel& fe = m.seat->fe;
    out.quad = std::array<int, 4>{fe.node_index(s.seat_nodes[0]), fe.node_index(s.seat_nodes[1]),
                                  fe.node_index(s.seat_nodes[3]), fe.node_index(s.seat_nodes[2])};
    out.attached.to = Attachment::To::Sled;
  } else if (!s.corners.empty()) {
    out.plane_F = cushion_face(
        contact::FinitePlane::from_corners(s.corners[0], s.corners[1], s.corners[2], s.overhang), s.thickness);
  } else {
    out.mesh = static_cast<int>(m.meshes.size());
    m.meshes.push_back(contact::load_triangle_mesh(s.mesh.string(), s.mesh_scale));
    out.p_FM = s.mesh_offset;
    const contact::TriangleMesh& mesh = m.meshes.back();
    SceneMesh scene{s.name, s.mesh.string(), {}, {}};
    for (const Vector3d& v : mesh.vertices()) scene.vertices.push_back(v.cast<float>());
    for (const auto& t : mesh.triangles()) scene.triangles.emplace_back(t[0], t[1], t[2]);
    m.scene_meshes.push_back(std::move(scene));
  }
  m.surfaces.push_back(std::move(out));
}

ContactPairVariant make_pair(const LawSpec& law, const std::optional<FrictionSpec>& f, const EllipsoidModel& e) {
  contact::CoulombFriction::Params fp;
  if (f) fp.mu = f->coefficient, fp.limit_speed = f->slip_speed;
  const contact::CoulombFriction friction(fp);
  if (law.type == "exponential") return contact::ContactPair(contact::ExponentialCushion(law.A, law.b, law.C0), friction);
  if (law.type == "linear") return contact::ContactPair(contact::SpringDamperContact(law.stiffness, law.damping), friction);
  if (law.type == "tabulated") {
    contact::TabulatedContact::Params p;
    p.loading = *law.loading;
    p.unloading = law.unloading;
    p.hysteresis_slope = law.hysteresis_slope.value_or(0.0);
    p.damping = law.damping;
    return contact::ContactPair(contact::TabulatedContact(p), friction);
  }
  contact::FoamSphereParams p;
  p.radius = law.radius.value_or(e.semi_axes.mean());
  p.thickness = law.thickness;
  p.crush_stress = law.crush_stress;
  p.backing_stiffness = law.backing_stiffness.value_or(0.0);
  p.yield_strain = law.yield_strain;
  p.densification_strain = law.densification_strain;
  p.densification_modulus = law.densification_modulus;
  p.unloading_slope = law.foam_unloading_slope.value_or(0.0);
  p.damping = law.damping;
  return contact::ContactPair(contact::FoamSphereContact(p), friction);
}

int find_ellipsoid(const Model& m, const std::string& name) {
  for (size_t i = 0; i < m.ellipsoids.size(); ++i)
    if (m.ellipsoids[i].name == name) return static_cast<int>(i);
  return -1;
}

int find_surface(const Model& m, const std::string& name) {
  for (size_t i = 0; i < m.surfaces.size(); ++i)
    if (m.surfaces[i].name == name) return static_cast<int>(i);
  return -1;
}

void add_contacts(const ContactSpec& c, const std::string& deck, Model& m) {
  const int surface = c.surface.empty() ? -1 : find_surface(m, c.surface);
  if (!c.surface.empty() && surface < 0)
    throw InputError({deck}, "contacts." + c.name + ".surface", "no surface '" + c.surface + "'");
  for (const std::string& body : c.bodies) {
    const int a = find_ellipsoid(m, body);
    const EllipsoidModel& e = m.ellipsoids[a];
    const std::string occupant = m.occupants[e.occupant].name;
    const std::string segment_ellipsoid = body.substr(occupant.size() + 1);
    auto add = [&](int b_surface, int b_other, const std::string& other_name) {
      ContactModel cm{c.name + (c.bodies.size() > 1 || c.other.size() > 1 ? ":" + body + "/" + other_name : ""), "", a,
                      b_surface, b_other, make_pair(c.law, c.friction, e), c.predict_impact};
      const bool cushion = b_surface >= 0 && m.surfaces[b_surface].kind == SurfaceKind::Cushion;
      cm.channel = occupant + (cushion ? ".cushion." : ".contact.") + segment_ellipsoid + "_" + other_name;
      m.contacts.push_back(std::move(cm));
    };
    if (surface >= 0) add(surface, -1, c.surface);
    for (const std::string& other : c.other) {
      const int b = find_ellipsoid(m, other);
      if (b == a) continue;
      std::string short_name = other;
      for (char& ch : short_name) ch = ch == '.' ? '_' : ch;
      add(-1, b, short_name);
    }
  }
}

// The seat row ahead: each face a seat_in_front surface on the sled, and a contact of every listed
// ellipsoid with it, with impact prediction (SOM-TA 4.1.7, 4.4.1). A face's name taken already
// by a deck surface is refused.
void add_seat_in_front(const SeatInFrontSpec& spec, const std::string& deck, Model& m) {
  const int first_break_over = static_cast<int>(m.break_overs.size());
  if (spec.break_over_moment)  // one hinge a back (seat_in_front_pivot), its surfaces and contacts added below
    for (int k = 0; k < static_cast<int>(spec.backs_y.size()); ++k) {
      BreakOverModel b;
      b.name = "front" + std::to_string(k + 1);
      b.pivot_F = seat_in_front_pivot(spec, k);
      b.moment = *spec.break_over_moment;
      m.break_overs.push_back(std::move(b));
    }
  for (const SeatInFrontFace& f : seat_in_front_faces(spec)) {
    if (find_surface(m, f.surface) >= 0)
      throw InputError({deck}, "environment.seat_in_front", "the seat in front names its surface '" + f.surface +
                                                                "', which the deck's surfaces already use");
    SurfaceSpec surface;
    surface.name = f.surface;
    surface.kind = "seat_in_front";
    surface.corners = {f.p1, f.p2, f.p3};
    add_surface(surface, m);
    ContactSpec contact;
    contact.name = f.surface;
    contact.bodies = spec.bodies;
    contact.surface = f.surface;
    const auto law = spec.laws.find(f.part);
    contact.law = law != spec.laws.end() ? law->second : spec.law;
    contact.predict_impact = true;
    const int first_contact = static_cast<int>(m.contacts.size());
    add_contacts(contact, deck, m);
    if (!spec.break_over_moment || !f.on_back) continue;
    BreakOverModel& b = m.break_overs[first_break_over + f.back];
    m.surfaces.back().break_over = first_break_over + f.back;
    b.surfaces.push_back(static_cast<int>(m.surfaces.size()) - 1);
    for (int i = first_contact; i < static_cast<int>(m.contacts.size()); ++i) b.contacts.push_back(i);
  }
}

int torso_ellipsoid(const Model& m, int occupant, bool upper) {
  // The SOM-TA belt bodies: eq. 45 (lower torso) and eq. 46 (upper torso).
  const char* names_upper[] = {"upper_torso", "chest", "thorax"};
  const char* names_lower[] = {"lower_torso", "pelvis"};
  for (size_t i = 0; i < m.ellipsoids.size(); ++i) {
    const EllipsoidModel& e = m.ellipsoids[i];
    if (e.occupant != occupant) continue;
    const std::string local = e.name.substr(m.occupants[occupant].name.size() + 1);
    for (const char* n : upper ? std::span<const char* const>(names_upper) : std::span<const char* const>(names_lower))
      if (local == n) return static_cast<int>(i);
  }
  for (size_t i = 0; i < m.ellipsoids.size(); ++i) {
    const EllipsoidModel& e = m.ellipsoids[i];
    if (e.occupant == occupant && e.region == (upper ? BodyRegion::Torso : BodyRegion::Pelvis)) return static_cast<int>(i);
  }
  return -1;
}

restraint::WebbingParams webbing_of(const BeltSpec& b) {
  restraint::WebbingParams w;
  w.loading = b.webbing;
  // Default unloading: 5x the first loading slope (docs/belts.md): stiff, so a cycle dissipates.
  const double first_slope = (b.webbing.y()[1] - b.webbing.y()[0]) / (b.webbing.x()[1] - b.webbing.x()[0]);
  w.unloading_slope = b.unloading_slope.value_or(5.0 * first_slope);
  w.slack = b.slack;
  return w;
}

// An anchor of a belt: in its frame (sled or ground), or carried by an FE seat node.
MultiBeltPoint anchor_point(const std::string& name, const AnchorSpec& a, const Model& m) {
  MultiBeltPoint p;
  p.name = name;
  p.p_FA = a.p_SA;
  if (a.attached_to == "ground") p.attached.to = Attachment::To::Ground;
  if (a.attached_to.rfind("node:", 0) == 0) {
    const fe::SeatModel& fe = m.seat->fe;
    p.node = fe.node_index(std::stoi(a.attached_to.substr(5)));
    p.arm = a.p_SA - fe.node_p0_W[p.node];
  }
  return p;
}

// type: multi (MADYMO §7): the path's names become anchors or body points, the retractor's anchor
// first; one webbing law and slip friction for all segments (the deck's).
void add_multi_belt(const BeltSpec& b, const std::string& deck, Model& m) {
  const std::string key = "belts." + b.name;
  int occupant = -1;
  for (size_t i = 0; i < m.occupants.size(); ++i)
    if (m.occupants[i].name == b.occupant) occupant = static_cast<int>(i);
  std::vector<std::string> names = b.path;
  if (b.retractor && names.back() == b.retractor->at) std::reverse(names.begin(), names.end());
  if (b.retractor && names.front() != b.retractor->at)
    throw InputError({deck}, key + ".retractor.at", "the retractor must sit at an end of the path (" + names.front() +
                                                        " or " + names.back() + "), not at '" + b.retractor->at + "'");
  std::vector<MultiBeltPoint> path;
  for (const std::string& name : names) {
    if (const auto a = b.anchors.find(name); a != b.anchors.end()) {
      path.push_back(anchor_point(name, a->second, m));
      continue;
    }
    MultiBeltPoint p;
    p.name = name;
    for (size_t i = 0; i < m.ellipsoids.size(); ++i)
      if (m.ellipsoids[i].name == name) p.ellipsoid = static_cast<int>(i);
    if (p.ellipsoid < 0)
      throw InputError({deck}, key + ".path", "'" + name + "' is neither an anchor of this belt nor an ellipsoid (occupant.ellipsoid)");
    path.push_back(p);
  }
  for (size_t i = 0; i < path.size(); ++i)
    if (path[i].ellipsoid < 0)
      m.anchors.push_back({b.name + "." + path[i].name, -1, static_cast<int>(m.multi_belts.size()), static_cast<int>(i),
                           b.anchors.at(path[i].name).allowable});
  if (path.front().ellipsoid >= 0 || path.back().ellipsoid >= 0)
    throw InputError({deck}, key + ".path", "a belt path starts and ends at anchors");
  std::vector<restraint::BeltSegmentParams> segments(path.size() - 1);
  for (restraint::BeltSegmentParams& s : segments) {
    s.webbing = webbing_of(b);
    s.friction = b.slip_friction;
  }
  for (size_t i = 1; i < segments.size(); ++i) segments[i].webbing.slack = 0.0;  // one slack, in the first segment
  std::optional<restraint::RetractorParams> retractor;
  if (b.retractor) {
    restraint::RetractorParams r;
    if (b.retractor->lock_time) r.lock_time = *b.retractor->lock_time;
    r.lock_acceleration = b.retractor->lock_acceleration;
    // The deck gives pay-out against force; the retractor wants force against pay-out.
    r.spool = b.retractor->payout ? Table1D(b.retractor->payout->y(), b.retractor->payout->x(), Table1D::Outside::Linear)
                                  : Table1D({0.0, 1.0}, {0.0, 1e12}, Table1D::Outside::Linear);  // no film spool: rigid
    retractor = r;
  }
  try {
    MultiBeltModel mb{b.name, occupant, restraint::SegmentBelt(segments, retractor)};
    mb.path = std::move(path);
    mb.width = b.width;
    m.multi_belts.push_back(std::move(mb));
  } catch (const std::invalid_argument& e) {
    throw InputError({deck}, key, e.what());
  }
}

void add_belt(const BeltSpec& b, const std::string& deck, Model& m) {
  const std::string key = "belts." + b.name;
  if (b.type == "multi") return add_multi_belt(b, deck, m);
  if (b.retractor)
    throw InputError({deck}, key + ".retractor", "retractors are not yet wired into the solver for lap, shoulder and "
                                                 "harness belts (remove it, or model the pay-out as slack)");
  int occupant = -1;
  for (size_t i = 0; i < m.occupants.size(); ++i)
    if (m.occupants[i].name == b.occupant) occupant = static_cast<int>(i);
  restraint::SomtaRestraintModel r;
  r.kind = b.type == "lap"              ? restraint::SomtaBeltKind::Lap
           : b.type == "shoulder_left"  ? restraint::SomtaBeltKind::ShoulderLeft
           : b.type == "shoulder_right" ? restraint::SomtaBeltKind::ShoulderRight
                                        : restraint::SomtaBeltKind::DoubleHarness;
  const restraint::WebbingParams w = webbing_of(b);
  r.lap_webbing = w;
  r.shoulder_webbing = w;
  r.shoulder_webbing.slack = 0.0;  // SOM-TA's slack is one input, taken up in the lap belt
  r.buckle_length = b.buckle_offset;
  r.chest_friction_fraction = b.chest_friction;
  // SOM-TA's belts lie in planar sections over one body each, which restraint/planar_wrap solves in
  // closed form; the nodes only draw the arc. Where the closed form does not apply (an anchor
  // inside a section), the relaxation falls back with these settings: 0.1 µm per sweep keeps the
  // length far below the webbing's strain resolution (1e-4 of ~0.5 m = 50 µm).
  r.path.nodes = 24;
  r.path.tolerance = 1e-7;
  BeltModel bm{b.name, occupant, restraint::SomtaRestraint(r)};  // the rest set below
  bm.width = b.width;
  bm.has_shoulder = r.kind != restraint::SomtaBeltKind::Lap;
  bm.p_SA1 = b.anchors.at("lap_left").p_SA;
  bm.p_SA2 = b.anchors.at("lap_right").p_SA;
  if (b.type == "shoulder_left") bm.p_SA3_left = b.anchors.at("shoulder").p_SA, bm.straps = {"shoulder_left"};
  if (b.type == "shoulder_right") bm.p_SA3_right = b.anchors.at("shoulder").p_SA, bm.straps = {"shoulder_right"};
  if (b.type == "harness") {
    bm.p_SA3_left = b.anchors.at("shoulder_left").p_SA;
    bm.p_SA3_right = b.anchors.at("shoulder_right").p_SA;
    bm.straps = {"shoulder_left", "shoulder_right"};
  }
  const std::pair<const char*, int> slots[] = {{"lap_left", 0}, {"lap_right", 1}, {"shoulder_left", 2}, {"shoulder_right", 3}};
  for (const auto& [name, a] : b.anchors) {
    const MultiBeltPoint p = anchor_point(name, a, m);
    if (p.attached.to == Attachment::To::Ground) bm.attached.to = Attachment::To::Ground;
    // The single shoulder anchor takes the slot of its side.
    int slot = name == "shoulder" ? (b.type == "shoulder_left" ? 2 : 3) : -1;
    for (const auto& [n, k] : slots)
      if (name == n) slot = k;
    if (slot < 0) continue;  // an anchor this configuration does not use
    m.anchors.push_back({b.name + "." + name, static_cast<int>(m.belts.size()), -1, slot, a.allowable});
    if (p.node < 0) continue;
    bm.anchor_node[slot] = p.node;
    bm.anchor_arm[slot] = p.arm;
  }
  bm.lower_torso = torso_ellipsoid(m, occupant, false);
  bm.upper_torso = torso_ellipsoid(m, occupant, true);
  if (bm.lower_torso < 0) throw InputError({deck}, key, "occupant '" + b.occupant + "' has no pelvis ellipsoid for the lap belt");
  if (bm.has_shoulder && bm.upper_torso < 0)
    throw InputError({deck}, key, "occupant '" + b.occupant + "' has no upper-torso ellipsoid for the shoulder belt");
  m.belts.push_back(std::move(bm));
}

// A spring's end: the sled, or a segment's point moved into its body frame (p_B = R_BG p_G + p_BGo).
std::pair<int, Vector3d> spring_end(const SpringEndSpec& e, const Model& m) {
  if (e.body == "sled") return {-1, e.point};
  const size_t dot = e.body.find('.');
  for (const OccupantModel& o : m.occupants)
    if (o.name == e.body.substr(0, dot))
      for (int k = 0; k < o.nbody; ++k)
        if (o.segment[k] == e.body.substr(dot + 1)) return {o.first_body + k, o.R_BG[k] * e.point + o.p_BGo[k]};
  throw std::invalid_argument("no segment '" + e.body + "'");  // the reader checked it
}

void add_spring(const SpringSpec& s, Model& m) {
  contact::TabulatedContact::Params law{s.loading, s.unloading, s.hysteresis_slope, s.elastic_limit, s.damping};
  SpringModel out{s.name, {}, {}, s.compression, contact::TabulatedContact(std::move(law)), s.free_length};
  for (int k = 0; k < 2; ++k) std::tie(out.body[k], out.p[k]) = spring_end(s.ends[k], m);
  m.springs.push_back(std::move(out));
}

void add_airbag(const AirbagSpec& a, Model& m) {
  AirbagModel out;
  out.name = a.name;
  out.attached.to = a.attached_to == "ground" ? Attachment::To::Ground : Attachment::To::Sled;
  for (size_t b = 0; b < m.belts.size(); ++b)  // the deck's references checked it names a lap-carrying belt
    if (a.attached_to == "belt:" + m.belts[b].name) out.belt = static_cast<int>(b);
  out.p_FO = a.p_FO;
  out.shape.semi_axes = a.semi_axes;
  airbag::GasBagParams& g = out.gas;
  g.gas = {a.k, a.gas_constant, a.ambient_pressure, a.ambient_temperature};
  g.inflator = {a.mass_flow, a.temperature};
  for (const AirbagSpec::Vent& v : a.vents) g.vents.push_back({v.name, v.area, v.discharge, v.open_pressure});
  g.full_volume = out.shape.volume();
  g.surface_area = out.shape.surface_area();
  g.permeability = a.permeability;
  g.heat_transfer = a.heat_transfer;
  g.validate();  // what the reader did not check is reported at the airbag
  for (const std::string& body : a.bodies) out.ellipsoids.push_back(find_ellipsoid(m, body));
  if (a.deploy_time) out.deploy_time = *a.deploy_time;
  if (a.deploy_acceleration) out.deploy_acceleration = *a.deploy_acceleration;
  out.deploy_delay = a.deploy_delay;
  m.airbags.push_back(std::move(out));
}

// The HSRI supplement's bag (wsu_bag.h): Table 1's values, its torso and its ellipsoids.
void add_wsu_airbag(const WsuAirbagSpec& a, Model& m) {
  WsuAirbagModel out;
  out.name = a.name;
  out.p_SA = a.center;
  airbag::WsuAirbagParams& p = out.params;
  airbag::WsuBagParams& b = p.bag;
  b.variant = a.variant == "passenger" ? airbag::WsuVariant::Passenger : airbag::WsuVariant::Driver;
  b.rho0 = a.gas_density;
  b.R0 = a.initial_radius;
  b.P0 = a.initial_pressure;
  b.h = a.membrane_thickness;
  b.E = a.membrane_modulus;
  b.t_begin = a.inflation_start;
  b.inflow = a.inflow;
  b.t_inflow_end = a.inflation_end;
  b.k = a.k;
  b.length = a.length;
  b.vent_pressure = a.vent_pressure;
  b.vent_area = a.vent_area;
  b.discharge = a.discharge;
  b.p_atm = a.atmosphere;
  p.rebound_modulus = a.rebound_modulus;
  p.modulus_switch = a.modulus_switch == "collapse" ? airbag::WsuModulusSwitch::AtCollapse : airbag::WsuModulusSwitch::AtRebound;
  p.torso_half_depth = a.torso_half_depth;
  p.torso_width = a.torso_width;
  p.bottomed_stiffness = a.bottomed_stiffness;
  p.max_collapse = a.max_collapse;
  p.collapse_force = a.collapse_force;
  p.force_tolerance = a.force_tolerance;
  p.axis = a.axis;
  p.validate();  // what the reader did not check is reported at the bag
  out.torso = find_ellipsoid(m, a.torso);
  if (out.torso < 0) throw std::invalid_argument("torso: no ellipsoid '" + a.torso + "'");
  for (const std::string& body : a.bodies) out.ellipsoids.push_back(find_ellipsoid(m, body));
  out.full_force_deflection = a.full_force_deflection;
  m.wsu_airbags.push_back(std::move(out));
}

pulse::PulseStandard standard_of(const std::string& name) {
  using S = pulse::PulseStandard;
  static const std::pair<const char*, S> table[] = {
      {"far25.562-test1", S::Part25Test1}, {"far25.562-test2", S::Part25Test2},
      {"far23.562-test1-first-row", S::Part23Test1FirstRow}, {"far23.562-test1-other-rows", S::Part23Test1OtherRows},
      {"far23.562-test2-first-row", S::Part23Test2FirstRow}, {"far23.562-test2-other-rows", S::Part23Test2OtherRows},
      {"far27.562-test1", S::Part27Test1}, {"far27.562-test2", S::Part27Test2},
      {"far29.562-test1", S::Part29Test1}, {"far29.562-test2", S::Part29Test2},
      {"mil-s-58095a-test1", S::MilS58095ATest1}, {"mil-s-58095a-test2", S::MilS58095ATest2},
      {"mil-s-85510-test1", S::MilS85510Test1}, {"mil-s-85510-test2", S::MilS85510Test2}};
  for (const auto& [n, s] : table)
    if (name == n) return s;
  throw std::invalid_argument("unknown standard pulse '" + name + "'");
}

// The seat DoFs the occupants' load depends on: the translations of the nodes carrying cushions
// (their planes and load shares) and the translations and rotations of anchor nodes (an anchor
// rides on its node's arm).
std::vector<int> seat_load_dofs(const Model& m) {
  std::set<int> dofs;
  for (const SurfaceModel& f : m.surfaces)
    if (f.quad)
      for (int node : *f.quad)
        for (int k = 0; k < 3; ++k) dofs.insert(6 * node + k);
  for (const BeltModel& b : m.belts)
    for (int node : b.anchor_node)
      if (node >= 0)
        for (int k = 0; k < 6; ++k) dofs.insert(6 * node + k);
  for (const MultiBeltModel& b : m.multi_belts)
    for (const MultiBeltPoint& p : b.path)
      if (p.node >= 0)
        for (int k = 0; k < 6; ++k) dofs.insert(6 * p.node + k);
  std::vector<int> free;
  for (int d : dofs)
    if (m.seat->fe.dof_code[d] == fe::DofCode::Free) free.push_back(d);
  return free;
}

}  // namespace

pulse::CrashPulse build_pulse(const PulseSpec& p, std::map<std::string, std::string>* facts) {
  if (p.standard) {
    const pulse::PulseStandard standard = standard_of(*p.standard);
    pulse::StandardPulseOptions options;
    options.yaw_right = p.standard_yaw_right;
    options.delta_v = p.standard_delta_v.value_or(0.0);
    options.peak = p.standard_peak.value_or(0.0);
    pulse::CrashPulse pulse = pulse::standard_pulse(standard, options);
    const pulse::PulseRequirement& req = pulse::requirement(standard);
    const pulse::PulseCheck check = pulse::check_pulse(pulse, req);
    if (facts) {
      (*facts)["standard"] = req.name;
      (*facts)["peak"] = number_text(check.figures.peak / kStandardGravity) + " g";
      (*facts)["delta_v"] = number_text(check.figures.delta_v) + " m/s";
      (*facts)["time_to_peak"] = number_text(check.figures.time_to_peak) + " s";
      (*facts)["check"] = check.message();
    }
    return pulse;
  }
  pulse::CrashPulseSpec spec;
  spec.name = "tabulated";
  spec.attitude0 = {p.yaw, p.pitch, p.roll};
  spec.v0_S0 = p.v0_S;
  spec.attitude_rate0 = p.attitude_rate0;
  const char* linear[] = {"x", "y", "z"};
  const char* angular[] = {"yaw", "pitch", "roll"};
  for (int i = 0; i < 3; ++i) {
    if (auto it = p.acceleration.find(linear[i]); it != p.acceleration.end()) spec.linear_accel[i] = it->second;
    if (auto it = p.acceleration.find(angular[i]); it != p.acceleration.end()) spec.attitude_accel[i] = it->second;
  }
  pulse::CrashPulse pulse(spec);
  if (facts) {
    (*facts)["attitude"] = "yaw " + number_text(p.yaw / kDegree) + " deg, pitch " + number_text(p.pitch / kDegree) + " deg, roll " +
                           number_text(p.roll / kDegree) + " deg";
    (*facts)["initial_velocity"] = number_text(p.v0_S.norm()) + " m/s";
    if (!spec.linear_accel[0].empty() || !spec.linear_accel[1].empty() || !spec.linear_accel[2].empty()) {
      Vector3d dir = -p.v0_S;
      if (dir.norm() < 1e-12) dir = Vector3d::UnitX();
      const pulse::PulseFigures f = pulse::figures_along(pulse, dir);
      (*facts)["peak"] = number_text(f.peak / kStandardGravity) + " g";
      (*facts)["delta_v"] = number_text(f.delta_v) + " m/s";
      (*facts)["time_to_peak"] = number_text(f.time_to_peak) + " s";
      (*facts)["duration"] = number_text(f.duration) + " s";
    }
  }
  return pulse;
}

namespace {

std::string item(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

// Runs one step of building the model. A model class that refuses a parameter the deck reader
// did not check (std::invalid_argument and the like) is reported as bad input at the deck item
// it came from, never as an internal message.
template <class Build>
void building(const DeckSpec& deck, const std::string& key_path, Build build) {
  try {
    build();
  } catch (const InputError&) {
    throw;
  } catch (const DivergenceError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(deck.place_of(key_path), key_path, e.what());
  }
}

}  // namespace

Model build_model(const DeckSpec& deck) {
  Model m;
  m.title = deck.title;
  m.deck_units = deck.units;
  m.deck_path = deck.path.string();
  m.deck_hash = deck.hash;
  m.solver = deck.solver;
  m.output = deck.output;
  m.regulation = deck.regulation;
  m.dual_upper_torso_straps = deck.dual_upper_torso_straps;
  m.tree.gravity_W = Vector3d(0, 0, -deck.gravity);
  m.occupant_specs = deck.occupants;
  try {
    m.pulse = build_pulse(deck.pulse, &m.pulse_facts);
  } catch (const std::invalid_argument& e) {
    throw InputError({m.deck_path}, "pulse", e.what());
  }
  for (size_t i = 0; i < deck.occupants.size(); ++i)
    building(deck, item("occupants", i), [&] { add_occupant(deck.occupants[i], static_cast<int>(i), m.deck_path, m); });
  building(deck, "seat", [&] {
    if (deck.seat.type == "rigid") add_rigid_seat(deck.seat, m), m.rigid_seat = true;
    if (deck.seat.type == "fe") m.seat = build_seat_coupling(deck.seat, m.deck_path);
  });
  for (size_t i = 0; i < deck.occupants.size(); ++i) m.occupants[i].seat_pan = seat_pan(deck, deck.occupants[i], m);
  for (size_t i = 0; i < deck.surfaces.size(); ++i) building(deck, item("surfaces", i), [&] { add_surface(deck.surfaces[i], m); });
  for (size_t i = 0; i < deck.contacts.size(); ++i)
    building(deck, item("contacts", i), [&] { add_contacts(deck.contacts[i], m.deck_path, m); });
  if (deck.seat_in_front)
    building(deck, "environment.seat_in_front", [&] { add_seat_in_front(*deck.seat_in_front, m.deck_path, m); });
  for (size_t i = 0; i < deck.belts.size(); ++i) building(deck, item("belts", i), [&] { add_belt(deck.belts[i], m.deck_path, m); });
  for (size_t i = 0; i < deck.airbags.size(); ++i)
    if (deck.airbags[i].enabled) building(deck, item("airbags", i), [&] { add_airbag(deck.airbags[i], m); });
  for (size_t i = 0; i < deck.springs.size(); ++i) building(deck, item("springs", i), [&] { add_spring(deck.springs[i], m); });
  for (size_t i = 0; i < deck.wsu_airbags.size(); ++i)
    building(deck, item("wsu_airbags", i), [&] { add_wsu_airbag(deck.wsu_airbags[i], m); });
  building(deck, "seat", [&] {
    if (m.seat) m.seat->load_dofs = seat_load_dofs(m);
  });
  building(deck, "occupants", [&] {
    mb::VecX q, v;
    initial_configuration(m, q, v);
    add_joint_resistances(q, m);
  });
  check_test_data(deck.test_data, deck.path.string(), m);
  m.rule = deck_rule(deck, m, criteria_mapping(m));  // needs the occupants' channels and the belts
  return m;
}

}  // namespace sim::solver
