#include "sim/solver/dynamics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/contact/ellipsoid_ellipsoid.h"
#include "sim/contact/ellipsoid_mesh.h"
#include "sim/contact/ellipsoid_plane.h"
#include "sim/fe/coupling.h"
#include "sim/fe/dynamic_solver.h"
#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"
#include "sim/multibody/aba.h"
#include "sim/multibody/energy.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/multibody/state_check.h"
#include "sim/solver/airbag_mount.h"
#include "sim/solver/belt_position.h"
#include "sim/solver/break_over.h"
#include "sim/solver/multi_belt.h"
#include "sim/solver/occupant_builder.h"
#include "sim/solver/wsu_airbag_run.h"

namespace sim::solver {
namespace {

using Eigen::Vector3d;

ContactStateVariant initial_contact_state(const ContactPairVariant& pair) {
  return std::visit([](const auto& p) -> ContactStateVariant { return typename std::decay_t<decltype(p)>::State{}; }, pair);
}

// The sled at time t, or held at its t = 0 pose with no motion.
pulse::SledKinematics sled_at(const Model& m, double t, SledMode mode) {
  if (mode == SledMode::Pulse) return m.pulse.at(t);
  pulse::SledKinematics k = m.pulse.at(0.0);
  k.v_WSo_W.setZero();
  k.a_WSo_W.setZero();
  k.a_WSo_S.setZero();
  k.w_WS_S.setZero();
  k.alpha_WS_S.setZero();
  return k;
}

// s.sled at time t: formed again only for another time or mode than it holds (the pulse's tables
// and the attitude's trigonometry cost about a tenth of a free-flight evaluation).
void place_sled(const Model& m, State& s, double t, SledMode mode) {
  const bool frozen = mode == SledMode::Frozen;
  if (s.sled_time == t && s.sled_frozen == frozen) return;
  s.sled = sled_at(m, t, mode);
  s.sled_time = t;
  s.sled_frozen = frozen;
}

contact::BodyMotion body_motion(const State& s, int b) {
  return {s.data.X_WB[b].p(), mb::v_WBo_W(s.data, b), mb::w_WB_W(s.data, b)};
}

contact::BodyMotion frame_motion(const State& s, Attachment a) {
  if (a.to == Attachment::To::Ground) return {};
  return {s.sled.p_WSo_W, s.sled.v_WSo_W, s.sled.R_WS * s.sled.w_WS_S};
}

Vector3d anchor_W(const Model& m, const State& s, const BeltModel& b, int k, const Vector3d& p_SA) {
  if (b.anchor_node[k] >= 0)  // carried by a seat node: it moves with the deformed seat
    return attachment_pose(s, {}).point_W(fe::point_on_node(m.seat->fe, *s.seat, b.anchor_node[k], b.anchor_arm[k]));
  return attachment_pose(s, b.attached).point_W(p_SA);
}

restraint::SomtaRestraintPose belt_pose(const Model& m, const State& s, const BeltModel& b) {
  restraint::SomtaRestraintPose pose;
  pose.p_WA1 = anchor_W(m, s, b, 0, b.p_SA1);
  pose.p_WA2 = anchor_W(m, s, b, 1, b.p_SA2);
  pose.p_WA3_left = anchor_W(m, s, b, 2, b.p_SA3_left);
  pose.p_WA3_right = anchor_W(m, s, b, 3, b.p_SA3_right);
  pose.lower_torso.ellipsoid = s.ellipsoid_W[b.lower_torso];
  if (b.upper_torso >= 0) pose.upper_torso.ellipsoid = s.ellipsoid_W[b.upper_torso];
  return pose;
}

// A cushion carried by four seat nodes: the plane through the deformed P1, P2, P3, raised by its
// zero-load thickness.
contact::FinitePlane seat_plane_S(const Model& m, const State& s, const SurfaceModel& f) {
  const std::array<int, 4>& q = *f.quad;  // (r0, r1, f0, f1) = (P1, P2, P4, P3)
  const fe::SeatModel& fe = m.seat->fe;
  return cushion_face(contact::FinitePlane::from_corners(fe::node_position(fe, *s.seat, q[0]),
                                                        fe::node_position(fe, *s.seat, q[1]),
                                                        fe::node_position(fe, *s.seat, q[3]), f.overhang),
                      f.thickness);
}

// The motion of the material point of a seat-carried cushion at p_WC on a dynamic seat: the
// sled's, plus the seat nodes' velocity relative to the sled, interpolated linearly over the three
// nodes the cushion plane passes through (at the point of the plane nearest to p_WC). The face's
// offset from the nodes (its thickness along the turning normal) is not differentiated: thickness
// × the pan's rotation rate is millimetres per second. A quasi-static seat has no velocity: its
// cushions move with the sled (docs/solver.md).
contact::BodyMotion seat_surface_motion(const Model& m, const State& s, const SurfaceModel& f, const Vector3d& p_WC) {
  const std::array<int, 4>& q = *f.quad;
  const fe::SeatModel& fe = m.seat->fe;
  const Eigen::Matrix3d& R_WS = s.sled.R_WS;
  const Vector3d p1 = fe::node_position(fe, *s.seat, q[0]);
  Eigen::Matrix<double, 3, 2> E;
  E << fe::node_position(fe, *s.seat, q[1]) - p1, fe::node_position(fe, *s.seat, q[3]) - p1;
  const Eigen::Vector2d l = (E.transpose() * E).ldlt().solve(E.transpose() * (R_WS.transpose() * (p_WC - s.sled.p_WSo_W) - p1));
  const std::vector<Vector3d>& v_S = s.seat->node_v_W;  // the seat model's frame is S
  const Vector3d v_seat_S = (1.0 - l.sum()) * v_S[q[0]] + l(0) * v_S[q[1]] + l(1) * v_S[q[3]];
  const Vector3d w_WS_W = R_WS * s.sled.w_WS_S;
  return {p_WC, s.sled.v_WSo_W + w_WS_W.cross(p_WC - s.sled.p_WSo_W) + R_WS * v_seat_S, w_WS_W};
}

// ---- stages -----------------------------------------------------------------------------------

void locate_contact(const Model& m, State& s, size_t i);
void contact_force(const Model& m, State& s, size_t i);

// Surface i in W: carried by its frame, or by the seat nodes under it.
void place_surface(const Model& m, State& s, size_t i) {
  const SurfaceModel& f = m.surfaces[i];
  const FramePose X = attachment_pose(s, f.attached);
  if (f.quad) s.plane_W[i] = seat_plane_S(m, s, f).transformed(X.R_WF, X.p_WF);
  else if (f.plane_F && f.break_over >= 0 && s.break_over_angle[f.break_over] != 0.0) {
    // Turned forward about the pivot line (y of its frame): p ↦ R (p − c) + c, then into W.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(s.break_over_angle[f.break_over], Vector3d::UnitY()).toRotationMatrix();
    const Vector3d& c = m.break_overs[f.break_over].pivot_F;
    s.plane_W[i] = f.plane_F->transformed(R, c - R * c).transformed(X.R_WF, X.p_WF);
  } else if (f.plane_F) s.plane_W[i] = f.plane_F->transformed(X.R_WF, X.p_WF);
}

// The moment about seat back k's pivot line (y of its frame, positive turning the top forward) of
// the forces its contacts put on it (minus those on the occupants), N·m.
double break_over_moment(const Model& m, const State& s, size_t k) {
  const BreakOverModel& b = m.break_overs[k];
  const FramePose X = attachment_pose(s, b.attached);
  const Vector3d c_W = X.point_W(b.pivot_F), axis_W = X.R_WF * Vector3d::UnitY();
  double moment = 0.0;
  for (int i : b.contacts) {
    const contact::ContactForce& f = s.contact_result[i].force;
    moment += axis_W.dot((f.p_WC - c_W).cross(-f.f_A_W));
  }
  return moment;
}

// Seat back k at angle phi, the occupants where they are: its surfaces placed, their contacts
// located and their forces evaluated; the moment about the pivot returned.
double break_over_moment_at(const Model& m, State& s, size_t k, double phi) {
  s.break_over_angle[k] = phi;
  for (int i : m.break_overs[k].surfaces) place_surface(m, s, i);
  for (int i : m.break_overs[k].contacts) {
    locate_contact(m, s, i);
    contact_force(m, s, i);
  }
  return break_over_moment(m, s, k);
}

// The accepted step's end for the seat backs in front that break over: each turned until the
// moment on it is at most its break-over moment (break_over.h), its contacts left evaluated there.
void break_backs_over(const Model& m, State& s) {
  constexpr double kMaxAngle = 1.5;  // rad: about flat on the seat pan ahead
  // A step's turn is searched within 0.02 rad (200 rad/s at 0.1 ms steps, ten times what a body at
  // 10 m/s on a 0.5 m lever drives): farther, the turned faces reach bodies elsewhere (the legs
  // under the back), and the moment is no longer the falling function the search needs.
  constexpr double kMaxStepTurn = 0.02;  // rad
  for (size_t k = 0; k < m.break_overs.size(); ++k) {
    const double phi0 = s.break_over_angle[k];
    const double phi = break_over_angle(phi0, m.break_overs[k].moment,
                                        [&](double a) { return break_over_moment_at(m, s, k, a); },
                                        std::min(kMaxStepTurn, kMaxAngle - phi0));
    s.break_over_moment[k] = break_over_moment_at(m, s, k, phi);
  }
}

// Geometry of contact i: the nearest points of its ellipsoid and the other ellipsoid or surface.
void locate_contact(const Model& m, State& s, size_t i) {
  const ContactModel& c = m.contacts[i];
  const contact::Ellipsoid& a = s.ellipsoid_W[c.ellipsoid];
  ContactResult& r = s.contact_result[i];
  r.a = body_motion(s, m.ellipsoids[c.ellipsoid].body);
  if (c.other >= 0) {
    r.point = contact::contact_ellipsoid_ellipsoid(a, s.ellipsoid_W[c.other]);
    r.b = body_motion(s, m.ellipsoids[c.other].body);
    return;
  }
  const SurfaceModel& f = m.surfaces[c.surface];
  if (f.plane_F || f.quad) {
    r.point = contact::contact_ellipsoid_plane(a, s.plane_W[c.surface]);
  } else {
    const FramePose X = attachment_pose(s, f.attached);
    r.point = contact::contact_ellipsoid_mesh(a, m.meshes[f.mesh], X.R_WF, X.point_W(f.p_FM), &s.mesh_scratch);
  }
  r.b = f.quad && m.seat->dynamic ? seat_surface_motion(m, s, f, r.point.p_WC()) : frame_motion(s, f.attached);
}

// f(pair, history) with contact i's pair, whatever its law, and that law's history state in s
// (const or not as s is).
template <class S, class F>
decltype(auto) visit_contact(const Model& m, S& s, size_t i, F&& f) {
  return std::visit(
      [&](const auto& pair) -> decltype(auto) {
        using Pair = std::decay_t<decltype(pair)>;
        return f(pair, std::get<typename Pair::State>(s.contact[i]));
      },
      m.contacts[i].pair);
}

// Force of contact i from its law and history.
void contact_force(const Model& m, State& s, size_t i) {
  ContactResult& r = s.contact_result[i];
  r.force = visit_contact(m, s, i, [&](const auto& pair, const auto& h) { return pair.force(h, r.point, r.a, r.b); });
}

// Gas bag i against its ellipsoids: the caps they take, the free volume left, the gas on its
// committed adiabat at that volume (gas_bag.h).
void locate_airbag(const Model& m, State& s, size_t i) {
  const AirbagModel& a = m.airbags[i];
  AirbagResult& r = s.airbag_result[i];
  const FramePose X = airbag_frame(s, a);
  r.p_WM = X.p_WF;
  r.R_WB = X.R_WF;
  r.p_WO = X.point_W(a.p_FO);
  r.contact.resize(a.ellipsoids.size());
  double taken = 0.0;
  for (size_t k = 0; k < a.ellipsoids.size(); ++k) {
    r.contact[k] = airbag::bag_contact(a.shape, X.R_WF, r.p_WO, s.ellipsoid_W[a.ellipsoids[k]]);
    taken += r.contact[k].cap_volume;
  }
  // A floor keeps V > 0 when occupants fill the bag; the adiabat's pressure is enormous there.
  r.free_volume = std::max(a.gas.full_volume - taken, 1e-6 * a.gas.full_volume);
  r.gas = airbag::gas_at(a.gas, s.airbag[i], r.free_volume);
  r.pressure = airbag::pressure(a.gas.gas, r.gas);
}

// The bag's push on each ellipsoid it flattens: (p − p_ambient) × the flat face's area along the
// normal from the bag into the ellipsoid, at the contact point.
void airbag_force(const Model& m, State& s, size_t i) {
  const AirbagModel& a = m.airbags[i];
  AirbagResult& r = s.airbag_result[i];
  const double gauge = r.pressure - a.gas.gas.p_ambient;
  r.f_W.assign(a.ellipsoids.size(), Vector3d::Zero());
  r.force = 0.0;
  if (!(gauge > 0.0)) return;
  for (size_t k = 0; k < a.ellipsoids.size(); ++k) {
    const airbag::BagContact& c = r.contact[k];
    if (!c.touching()) continue;
    r.f_W[k] = gauge * c.area * c.point.n_W;
    r.force += gauge * c.area;
    const int body = m.ellipsoids[a.ellipsoids[k]].body;
    const Vector3d p_WC = c.point.p_WC();
    mb::add_point_force_W(m.tree, s.f_ext_W, body, p_WC, r.f_W[k]);
    s.power += r.f_W[k].dot(body_motion(s, body).velocity_of(p_WC));
  }
}

// The accepted step's end for bag i: deployment (fixed time, or the sled's acceleration sensed at
// accepted steps like the retractors' sensor), then the gas committed (gas_bag.h).
void commit_airbag(const Model& m, State& s, size_t i, double dt) {
  const AirbagModel& a = m.airbags[i];
  airbag::GasBagState& g = s.airbag[i];
  if (!g.deployed && s.mb.t >= a.deploy_time) airbag::deploy(g, a.deploy_time);
  if (!g.deployed && s.sled.a_WSo_S.norm() >= a.deploy_acceleration) airbag::deploy(g, s.mb.t + a.deploy_delay);
  airbag::commit(a.gas, g, s.mb.t, dt, s.airbag_result[i].free_volume);
}

void belt_force(const Model& m, State& s, size_t i) {
  s.belt_result[i] = m.belts[i].restraint.evaluate(s.belt[i], belt_pose(m, s, m.belts[i]));
}

// A spring's force on its body ends (a sled end's reaction goes into the prescribed sled).
void spring_force(const Model& m, State& s, size_t i) {
  const SpringResult& r = s.spring_result[i] = evaluate_spring(m, s, i);
  if (r.force == 0.0) return;
  for (int k = 0; k < 2; ++k) {
    const int body = m.springs[i].body[k];
    if (body < 0) continue;
    const Vector3d f_W = k == 0 ? r.f0_W : Vector3d(-r.f0_W);
    mb::add_point_force_W(m.tree, s.f_ext_W, body, r.p_W[k], f_W);
    s.power += f_W.dot(body_motion(s, body).velocity_of(r.p_W[k]));
  }
}

// Each spring's free length (the deck's, or its length now) and a fresh history: when the belts
// are fitted, at the start of the pulse.
void fit_springs(const Model& m, State& s) {
  s.spring.assign(m.springs.size(), {});
  s.spring_free_length.resize(m.springs.size());
  for (size_t i = 0; i < m.springs.size(); ++i) s.spring_free_length[i] = m.springs[i].free_length.value_or(spring_length(m, s, i));
}

void fwd_position(const Model& m, State& s, double t, const mb::VecX& q, const mb::VecX& v, SledMode mode) {
  mb::forward_kinematics(m.tree, q, v, s.data);                    // poses and velocities of the bodies
  place_sled(m, s, t, mode);                                       // the sled frame S in W
  for (size_t i = 0; i < m.surfaces.size(); ++i) place_surface(m, s, i);
  for (size_t i = 0; i < m.ellipsoids.size(); ++i) {               // contact ellipsoids in W
    const EllipsoidModel& e = m.ellipsoids[i];
    const mb::Transform& X_WB = s.data.X_WB[e.body];
    s.ellipsoid_W[i] = {e.semi_axes, X_WB.R() * e.R_BE, X_WB.R() * e.p_BE + X_WB.p()};
  }
  for (size_t i = 0; i < m.contacts.size(); ++i) locate_contact(m, s, i);
  for (size_t i = 0; i < m.airbags.size(); ++i) locate_airbag(m, s, i);
  for (size_t i = 0; i < m.wsu_airbags.size(); ++i) locate_wsu_airbag(m, s, i);
}

void fwd_force(const Model& m, State& s, const mb::VecX& q, const mb::VecX& v) {
  s.qfrc_joint.setZero();
  for (size_t i = 0; i < m.resistances.size(); ++i)               // joint resistance
    add_joint_resistance(m.tree, s.data, m.resistances[i], s.resistance[i], q, v, s.qfrc_joint);
  if (s.seating_damping.size() == v.size()) s.qfrc_joint -= s.seating_damping.cwiseProduct(v);
  s.power = s.qfrc_joint.dot(v);
  for (mb::Force& f : s.f_ext_W) f = mb::Force::Zero();
  for (size_t i = 0; i < m.contacts.size(); ++i) {                 // contact laws
    const ContactModel& c = m.contacts[i];
    contact_force(m, s, i);
    const ContactResult& r = s.contact_result[i];
    if (r.force.normal == 0.0 && r.force.f_A_W.isZero()) continue;
    const int a = m.ellipsoids[c.ellipsoid].body;
    mb::add_point_force_W(m.tree, s.f_ext_W, a, r.force.p_WC, r.force.f_A_W);
    s.power += r.force.f_A_W.dot(r.a.velocity_of(r.force.p_WC));
    if (c.other >= 0) {
      const int b = m.ellipsoids[c.other].body;
      mb::add_point_force_W(m.tree, s.f_ext_W, b, r.force.p_WC, -r.force.f_A_W);
      s.power -= r.force.f_A_W.dot(r.b.velocity_of(r.force.p_WC));
    }
  }
  for (size_t i = 0; i < m.belts.size() && s.belts_active; ++i) {  // belts
    const BeltModel& b = m.belts[i];
    belt_force(m, s, i);
    const restraint::SomtaRestraintOutput& out = s.belt_result[i];
    const auto apply = [&](int ellipsoid, const restraint::SegmentResultant& f) {
      if (ellipsoid < 0 || f.f_W.isZero()) return;
      const int body = m.ellipsoids[ellipsoid].body;
      mb::add_point_force_W(m.tree, s.f_ext_W, body, f.p_W, f.f_W);
      s.power += f.f_W.dot(body_motion(s, body).velocity_of(f.p_W));
    };
    apply(b.lower_torso, out.lower_torso);
    apply(b.upper_torso, out.upper_torso);
  }
  for (size_t k = 0; k < m.multi_belts.size() && s.belts_active; ++k) {  // multi-segment belts
    evaluate_multi_belt(m, s, k);
    const std::vector<MultiBeltPoint>& path = m.multi_belts[k].path;
    const restraint::SegmentBelt::Output& out = s.multi_belt_result[k];
    for (size_t i = 0; i + 1 < path.size(); ++i)
      for (const auto& [point, f_W] : {std::pair{i, out.f_p1_W[i]}, std::pair{i + 1, out.f_p2_W[i]}}) {
        if (path[point].ellipsoid < 0 || f_W.isZero()) continue;
        const int body = m.ellipsoids[path[point].ellipsoid].body;
        const Vector3d p_W = multi_belt_point_W(m, s, k, point);
        mb::add_point_force_W(m.tree, s.f_ext_W, body, p_W, f_W);
        s.power += f_W.dot(body_motion(s, body).velocity_of(p_W));
      }
  }
  for (size_t i = 0; i < m.springs.size() && s.belts_active; ++i) spring_force(m, s, i);  // discrete springs
  for (size_t i = 0; i < m.airbags.size(); ++i) airbag_force(m, s, i);  // gas bags
  for (size_t k = 0; k < m.break_overs.size(); ++k) s.break_over_moment[k] = break_over_moment(m, s, k);
  for (size_t i = 0; i < m.wsu_airbags.size(); ++i) wsu_airbag_force(m, s, i);  // Wayne State bags
}

// Featherstone's ABA on the kinematics fwd_position left in s.data for the same (q, v).
void fwd_acceleration(const Model& m, State& s) {
  mb::aba_from_kinematics(m.tree, s.qfrc_joint, s.f_ext_W, s.data, s.qdd);
  ++s.evaluations;
}

// Which part of the cushion reactions a seat load holds: all of it, or the elastic part alone.
enum class CushionPart { Total, Elastic };

contact::ContactForce elastic_contact_force(const Model& m, const State& s, size_t i) {
  const ContactResult& r = s.contact_result[i];
  return visit_contact(m, s, i, [&](const auto& pair, const auto& h) { return pair.elastic_force(h, r.point, r.a, r.b); });
}

// The seat's share of the occupant loads now: cushion reactions on the seat_nodes surfaces and
// the belt pulls on seat-node anchors, as nodal loads in S.
Eigen::VectorXd seat_load(const Model& m, const State& s, CushionPart part = CushionPart::Total) {
  const fe::SeatModel& fe = m.seat->fe;
  Eigen::VectorXd load = fe::zero_load(fe);
  const Eigen::Matrix3d R_SW = s.sled.R_WS.transpose();
  for (size_t i = 0; i < m.contacts.size(); ++i) {
    const ContactModel& c = m.contacts[i];
    if (c.surface < 0 || !m.surfaces[c.surface].quad) continue;
    const contact::ContactForce f = part == CushionPart::Total ? s.contact_result[i].force : elastic_contact_force(m, s, i);
    if (f.f_A_W.isZero()) continue;
    fe::add_force_on_quad(fe, *s.seat, *m.surfaces[c.surface].quad, R_SW * (f.p_WC - s.sled.p_WSo_W),
                          -(R_SW * f.f_A_W), load);
  }
  for (size_t i = 0; i < m.belts.size() && s.belts_active; ++i) {
    const BeltModel& b = m.belts[i];
    const restraint::SomtaRestraintOutput& out = s.belt_result[i];
    const Vector3d f_W[4] = {out.f_A1_W, out.f_A2_W, out.f_A3_left_W, out.f_A3_right_W};
    for (int k = 0; k < 4; ++k)
      if (b.anchor_node[k] >= 0) fe::add_force_on_node(fe, *s.seat, b.anchor_node[k], b.anchor_arm[k], R_SW * f_W[k], load);
  }
  for (size_t k = 0; k < m.multi_belts.size() && s.belts_active; ++k) {
    const std::vector<MultiBeltPoint>& path = m.multi_belts[k].path;
    const restraint::SegmentBelt::Output& out = s.multi_belt_result[k];
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      if (path[i].node >= 0) fe::add_force_on_node(fe, *s.seat, path[i].node, path[i].arm, R_SW * out.f_p1_W[i], load);
      if (path[i + 1].node >= 0)
        fe::add_force_on_node(fe, *s.seat, path[i + 1].node, path[i + 1].arm, R_SW * out.f_p2_W[i], load);
    }
  }
  return load;
}

bool rides_on_seat(const BeltModel& b) {
  return std::any_of(b.anchor_node.begin(), b.anchor_node.end(), [](int node) { return node >= 0; });
}
bool rides_on_seat(const MultiBeltModel& b) {
  return std::any_of(b.path.begin(), b.path.end(), [](const MultiBeltPoint& p) { return p.node >= 0; });
}

// The seat-carried cushion planes placed where the seat now is and their contacts located (their
// forces evaluated when `forces`). in_range: each contact's in-range status to keep, or null for
// the status the geometry gives.
void relocate_seat_carried(const Model& m, State& s, const std::vector<char>* in_range, bool forces) {
  for (size_t i = 0; i < m.surfaces.size(); ++i)
    if (m.surfaces[i].quad) place_surface(m, s, i);
  for (size_t i = 0; i < m.contacts.size(); ++i) {
    const ContactModel& c = m.contacts[i];
    if (c.surface < 0 || !m.surfaces[c.surface].quad) continue;
    locate_contact(m, s, i);
    if (in_range) s.contact_result[i].point.in_range = (*in_range)[i];
    if (forces) contact_force(m, s, i);
  }
}

// The seat-carried cushions and belts where the seat now is, the occupants in their current pose:
// the cushion planes placed, their contacts located (and their forces evaluated when `forces`),
// the belts on seat-node anchors evaluated. in_range: each contact's in-range status to keep, or
// null for the status the geometry gives.
void refresh_seat_carried(const Model& m, State& s, const std::vector<char>* in_range, bool forces) {
  relocate_seat_carried(m, s, in_range, forces);
  for (size_t i = 0; i < m.belts.size() && s.belts_active; ++i)
    if (rides_on_seat(m.belts[i])) belt_force(m, s, i);
  for (size_t k = 0; k < m.multi_belts.size() && s.belts_active; ++k)
    if (rides_on_seat(m.multi_belts[k])) evaluate_multi_belt(m, s, k);
}

// The elastic part of the occupants' load on the seat (nodal loads in S) with the occupants in
// their current pose and the seat in its current configuration. Each contact keeps the in-range
// status it had at the start of the solve (in_range0): a body at the edge of a finite cushion
// would otherwise switch its force on and off as the seat moves under it.
Eigen::VectorXd elastic_load_on_seat(const Model& m, State& s, const std::vector<char>& in_range0) {
  refresh_seat_carried(m, s, &in_range0, false);
  return seat_load(m, s, CushionPart::Elastic);
}

// The workspace after the seat has moved under occupants that have not: the accepted state's
// evaluation (same t, q, v and sled mode) holds for everything but the seat-carried cushions and
// belts, so only those are located again; the forces are all evaluated again, the commit before
// the seat's step having changed the histories they depend on.
void seat_moved(const Model& m, State& s) {
  relocate_seat_carried(m, s, nullptr, false);
  fwd_force(m, s, s.mb.q, s.mb.v);
}

// The loads on a dynamic seat's lumped masses in the sled frame S at sled state k (S, N): weight
// and the d'Alembert load of the moving frame, −m·(a_So + α × r + ω × (ω × r) + 2 ω × v − g) at
// each node (r, v: the node's position and velocity in S). Rotary inertia gets none: its frame
// terms are second order for the small node triads' spin.
Eigen::VectorXd seat_inertial_load(const Model& m, const fe::SeatState& seat, const pulse::SledKinematics& k) {
  const fe::SeatModel& fe = m.seat->fe;
  Eigen::VectorXd load = fe::zero_load(fe);
  const Vector3d g_S = k.R_WS.transpose() * m.tree.gravity_W;
  const Vector3d& w = k.w_WS_S;
  for (int n = 0; n < fe.nnode; ++n) {
    const Vector3d r = fe::node_position(fe, seat, n), &v = seat.node_v_W[n];
    const Vector3d a_frame = k.a_WSo_S + k.alpha_WS_S.cross(r) + w.cross(w.cross(r)) + 2.0 * w.cross(v);
    load.segment<3>(6 * n) = fe.node_mass[n] * (g_S - a_frame);
  }
  return load;
}

// The seat's equilibrium at seat time warp_time + t (SOM-TA eq. 60) under the loads of the
// occupants in their accepted pose. The loads depend on the seat's own deflection (cushion planes
// and anchors move with the nodes), so they enter the equilibrium iterations as a
// configuration-dependent load with its stiffness (fe::ConfigurationLoad): a stroking absorber
// under stiff belts converges where alternating seat solves and load updates diverge. Only the
// elastic part of the cushion reactions follows the deflection; the damping and friction parts are
// held at their values at the start of the solve (they jump as a contact closes, which Newton
// cannot resolve). The FE solver iterates on *s.seat itself, which the cushion planes and anchors
// read.
//
// A belt can still make the load jump (its path over the pelvis snaps to another wrap). When the
// coupled iterations fail, the step falls back to SOM-TA's scheme, the seat under the loads of the
// step (counted in seat_lagged_solves); only when that fails too has the seat no equilibrium.
void solve_seat(const Model& m, State& s, SledMode mode) {
  const fe::SeatModel& fe = m.seat->fe;
  const double t_seat = m.seat->warp_time + (mode == SledMode::Pulse ? s.mb.t : 0.0);
  fe::SolveOptions options;
  options.reuse_tangent = true;
  options.extrapolate = m.seat->extrapolate;  // the occupants' load changes smoothly from step to step
  // A dynamic seat is seated in equilibrium with its weight (its masses start at rest).
  const Eigen::VectorXd own = m.seat->dynamic ? seat_inertial_load(m, *s.seat, s.sled) : fe::zero_load(fe);
  const Eigen::VectorXd total = seat_load(m, s) + own;
  const Eigen::VectorXd rate_part = total - seat_load(m, s, CushionPart::Elastic);
  std::vector<char> in_range0(m.contacts.size());
  for (size_t i = 0; i < m.contacts.size(); ++i) in_range0[i] = s.contact_result[i].point.in_range;
  fe::ConfigurationLoad occupants{
      // The explicit return type evaluates the sum here; a deduced one would be an Eigen
      // expression holding the temporary load after it is destroyed.
      [&](const fe::SeatState&) -> Eigen::VectorXd { return rate_part + elastic_load_on_seat(m, s, in_range0); },
      m.seat->load_dofs};
  // Equilibrium to 0.1 % of the largest nodal load the occupants put on the seat (Abaqus's default
  // force criterion is 0.5 % of the average force), at least 1 N (cushion edges make the load jump
  // below that). The coupling itself is good to about the load's change over a step (the seat
  // lags the occupants by one: docs/solver.md), tens of N in a crash: a 1 N residual there bought
  // nothing but Newton iterations (docs/performance.md, "Seat solve tolerance").
  // A seat no occupant load couples to (a seat-only deck: its loads are the deck's tables, which do
  // not jump) is converged to the FE solver's own tolerance instead: the 1 N let a seat-only
  // cantilever's tip come out 0.37 % short and scatter between samples.
  occupants.tolerance = m.seat->load_dofs.empty() ? 0.0 : std::max(1.0, 1e-3 * total.lpNorm<Eigen::Infinity>());
  const fe::SeatCheckpoint committed = fe::checkpoint(*s.seat);
  try {
    fe::SolveOptions coupled = options;
    coupled.max_bisections = 3;  // a jump does not go away in smaller steps: fall back soon
    fe::solve_equilibrium(fe, *s.seat, t_seat, occupants, coupled);
  } catch (const DivergenceError&) {
    fe::restore(committed, *s.seat);
    ++s.seat_lagged_solves;
    try {
      fe::solve_equilibrium(fe, *s.seat, t_seat, total, options);
    } catch (const DivergenceError& e) {  // on the run's clock, not the seat's (which includes the warp)
      throw DivergenceError(s.mb.t, e.body(), e.quantity(), e.value());
    }
  }
  seat_moved(m, s);
}

// The occupants' load on a moving seat (nodal loads in S) with the occupants held at their
// accepted state and the seat where it now is: the seat-carried cushions (with the seat's
// velocity) and belts, in full.
Eigen::VectorXd occupant_load_on_moving_seat(const Model& m, State& s) {
  refresh_seat_carried(m, s, nullptr, true);
  return seat_load(m, s);
}

// A dynamic seat (coupling: dynamic) from its time to the occupants' accepted time: explicit
// central differences (fe::step_explicit) in equal substeps no longer than the stable step,
// under the occupants' load (occupants held at the accepted state: a staggered scheme, the
// occupants having seen the seat as it was at the step's start), its weight and the sled frame's
// d'Alembert load at each substep's time. The stable step is the Gershgorin bound of the elastic
// tangent (fe::stable_time_step: plastic hinges and stroking absorbers unload along their elastic
// slope at any step, so their current, softer tangent cannot bound it), formed again every
// kStableStepCheck of run time (for the geometric stiffness; the 0.8 safety covers it in between).
void advance_seat(const Model& m, State& s) {
  constexpr double kStableStepCheck = 1e-3;  // s
  const fe::SeatModel& fe = m.seat->fe;
  const double warp = m.seat->warp_time;
  if (!(s.seat_stable_dt > 0.0) || s.mb.t >= s.seat_stable_dt_time + kStableStepCheck) {
    s.seat_stable_dt = fe::stable_time_step(fe, *s.seat);
    s.seat_stable_dt_time = s.mb.t;
  }
  const double span = warp + s.mb.t - s.seat->time;
  // At least one substep: a seat with no stiffness on its free DoFs has no stability bound (∞).
  const int n = span > 0.0 ? std::max(1, static_cast<int>(std::ceil(span / s.seat_stable_dt))) : 0;
  const double dt = n > 0 ? span / n : 0.0;
  try {
    for (int k = 0; k < n; ++k) {
      const pulse::SledKinematics sled = sled_at(m, s.seat->time + dt - warp, SledMode::Pulse);
      fe::step_explicit_coupled(
          fe, *s.seat, dt,
          [&](const fe::SeatState& seat) -> Eigen::VectorXd {
            return occupant_load_on_moving_seat(m, s) + seat_inertial_load(m, seat, sled);
          },
          m.seat->mass_damping);
    }
  } catch (const DivergenceError& e) {  // on the run's clock, not the seat's (which includes the warp)
    throw DivergenceError(s.mb.t, e.body(), e.quantity(), e.value());
  }
  seat_moved(m, s);
}

}  // namespace

FramePose attachment_pose(const State& s, Attachment a) {
  if (a.to == Attachment::To::Ground) return {Eigen::Matrix3d::Identity(), Vector3d::Zero()};
  return {s.sled.R_WS, s.sled.p_WSo_W};
}

State::State(const Model& m)
    : impacts(std::max<int>(1, static_cast<int>(m.contacts.size())), 1),
      break_over_angle(m.break_overs.size(), 0.0),
      data(m.tree),
      plane_W(m.surfaces.size()),
      ellipsoid_W(m.ellipsoids.size()),
      contact_result(m.contacts.size()),
      airbag_result(m.airbags.size()),
      spring_result(m.springs.size()),
      wsu_airbag_result(m.wsu_airbags.size()),
      belt_result(m.belts.size()),
      multi_belt_result(m.multi_belts.size()),
      f_ext_W(static_cast<size_t>(m.tree.nbody), mb::Force::Zero()),
      qfrc_joint(mb::VecX::Zero(m.tree.nv)),
      qdd(mb::VecX::Zero(m.tree.nv)),
      break_over_moment(m.break_overs.size(), 0.0) {
  initial_wsu_airbags(m, *this);  // a State is never without its bags' states
}

void evaluate(const Model& m, State& s, double t, const mb::VecX& q, const mb::VecX& v, SledMode mode) {
  fwd_position(m, s, t, q, v, mode);
  fwd_force(m, s, q, v);
  fwd_acceleration(m, s);
}


double mechanical_energy(const Model& m, const State& s) {
  return mb::kinetic_energy(m.tree, s.data) + mb::gravity_potential(m.tree, s.data);
}

State initial_state(const Model& m) {
  State s(m);
  if (m.seat) {
    s.seat = fe::initial_state(m.seat->fe);
    apply_floor_warp(*m.seat, *s.seat);  // before the occupants load it (SOM-TA: warped, then the pulse)
  }
  s.structure = initial_envelope(m);
  initial_configuration(m, s.mb.q, s.mb.v);
  s.mb.t = 0.0;
  for (const ContactModel& c : m.contacts) s.contact.push_back(initial_contact_state(c.pair));
  s.airbag.assign(m.airbags.size(), airbag::GasBagState{});
  fwd_position(m, s, 0.0, s.mb.q, s.mb.v, SledMode::Pulse);
  for (const JointResistanceModel& r : m.resistances)
    s.resistance.push_back(initial_resistance_state(m.tree, s.data, r, s.mb.q));
  for (const BeltModel& b : m.belts) s.belt.push_back(b.restraint.initial_state(belt_pose(m, s, b)));
  fit_belt_positions(m, s);
  fit_multi_belts(m, s);
  fit_springs(m, s);
  evaluate(m, s, 0.0, s.mb.q, s.mb.v);
  s.energy0 = mechanical_energy(m, s);
  s.power_prev = s.power;
  return s;
}

void fit_belts(const Model& m, State& s) {
  fwd_position(m, s, s.mb.t, s.mb.q, s.mb.v, SledMode::Pulse);
  s.belt.clear();
  for (const BeltModel& b : m.belts) s.belt.push_back(b.restraint.initial_state(belt_pose(m, s, b)));
  fit_belt_positions(m, s);
  fit_multi_belts(m, s);
  fit_springs(m, s);
  s.belts_active = true;
  evaluate(m, s, s.mb.t, s.mb.q, s.mb.v);
}

void reset_energy_reference(const Model& m, State& s) {
  evaluate(m, s, s.mb.t, s.mb.q, s.mb.v);
  s.energy0 = mechanical_energy(m, s);
  s.work_external = 0.0;
  s.power_prev = s.power;
}

void equilibrate_seat(const Model& m, State& s) {
  if (!m.seat) return;
  // With the sled as the pulse has it at this time: the occupants already move with its initial
  // velocity, and a frozen sled would leave the contacts evaluated at their speed relative to it.
  solve_seat(m, s, SledMode::Pulse);
  fwd_acceleration(m, s);  // solve_seat left positions and forces at s.mb
}

namespace {

// The history committed at the state whose positions and forces the workspace holds, the seat's
// step, the external work, and the workspace left as the next step's first evaluation needs it,
// accelerations included.
void commit_step(const Model& m, State& s, double dt, SledMode mode, std::optional<double> work) {
  for (size_t i = 0; i < m.resistances.size(); ++i) commit_joint_resistance(m.tree, s.data, m.resistances[i], s.resistance[i], s.mb.q);
  for (size_t i = 0; i < m.contacts.size(); ++i) {
    const ContactResult& r = s.contact_result[i];
    visit_contact(m, s, i, [&](const auto& pair, auto& h) { pair.commit(h, r.point, r.a, r.b, dt); });
    if (m.contacts[i].predict_impact) {
      const contact::ContactVelocity cv = r.point.in_range ? contact::contact_velocity(r.point, r.a, r.b)
                                                           : contact::ContactVelocity{};
      s.impacts.update(static_cast<int>(i), 0, s.mb.t, -r.point.penetration, -cv.penetration_rate, r.point.p_WC(),
                       r.point.in_range);
    }
  }
  if (mode == SledMode::Pulse) break_backs_over(m, s);  // not while the occupants settle
  for (size_t i = 0; i < m.belts.size() && s.belts_active; ++i) m.belts[i].restraint.commit(s.belt[i], s.belt_result[i]);
  for (size_t k = 0; k < m.multi_belts.size() && s.belts_active; ++k)
    m.multi_belts[k].belt.commit(s.multi_belt[k], s.multi_belt_result[k], s.mb.t);
  for (size_t i = 0; i < m.springs.size() && s.belts_active; ++i)
    m.springs[i].law.commit(s.spring[i], s.spring_result[i].deformation, s.spring_result[i].rate);
  if (mode == SledMode::Pulse)  // the sled held still for seating neither fires nor fills a bag
    for (size_t i = 0; i < m.airbags.size(); ++i) {
      commit_airbag(m, s, i, dt);
      locate_airbag(m, s, i);  // the new gas at this state: the seat's solve below re-forms the forces from it
    }
  if (mode == SledMode::Pulse)
    for (size_t i = 0; i < m.wsu_airbags.size(); ++i) {
      commit_wsu_airbag(m, s, i, dt);
      locate_wsu_airbag(m, s, i);
    }
  if (m.seat && m.seat->dynamic && mode == SledMode::Pulse) advance_seat(m, s);
  else if (m.seat) solve_seat(m, s, mode);
  if (mode == SledMode::Pulse) update_envelope(m, s, s.mb.t, s.structure);
  s.work_external += work ? *work : 0.5 * (s.power_prev + s.power) * dt;
  s.power_prev = s.power;
  // The committed history changes the forces at this very state, not its positions (the commit
  // placed again what it moved: the seat backs, the bags): the forces and accelerations are
  // formed again, and the workspace is the evaluation at s.mb that the integrator takes for the
  // next step's first stage (solve_seat has formed the forces itself).
  if (!m.seat) fwd_force(m, s, s.mb.q, s.mb.v);
  fwd_acceleration(m, s);
}

}  // namespace

// The commit needs the accepted state's positions and forces with the history as it stood, not
// its accelerations: those are formed once, after the commit, and checked there (the ones the
// next step integrates). One ABA a step fewer (issue 23).
void accept_step(const Model& m, State& s, double dt, SledMode mode, std::optional<double> work) {
  mb::check_state(m.tree, s.mb);
  fwd_position(m, s, s.mb.t, s.mb.q, s.mb.v, mode);
  fwd_force(m, s, s.mb.q, s.mb.v);
  commit_step(m, s, dt, mode, work);
  mb::check_acceleration(m.tree, s.mb.t, s.qdd);
}

void accept_evaluated_step(const Model& m, State& s, double dt, SledMode mode, std::optional<double> work) {
  mb::check_state(m.tree, s.mb);
  mb::check_acceleration(m.tree, s.mb.t, s.qdd);
  commit_step(m, s, dt, mode, work);
}

}  // namespace sim::solver
