#include "sim/solver/occupant_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/multibody/configuration.h"
#include "sim/multibody/kinematics.h"
#include "sim/pulse/attitude.h"
#include "sim/solver/initial_velocity.h"

namespace sim::solver {
namespace {

using mb::Mat3;
using mb::Vec3;

// [φ, θ, ψ] -> Rx(φ)·Ry(θ)·Rz(ψ), the intrinsic x-y′-z″ angles the deck and files use.
Mat3 rotation_xyz(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a[0], Vec3::UnitX()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(a[2], Vec3::UnitZ()))
      .toRotationMatrix();
}

BodyRegion region_of(const std::string& r) {
  static const std::pair<const char*, BodyRegion> table[] = {
      {"head", BodyRegion::Head},       {"neck", BodyRegion::Neck},       {"torso", BodyRegion::Torso},
      {"pelvis", BodyRegion::Pelvis},   {"upper_arm", BodyRegion::UpperArm}, {"forearm", BodyRegion::Forearm},
      {"thigh", BodyRegion::Thigh},     {"lower_leg", BodyRegion::LowerLeg}, {"foot", BodyRegion::Foot}};
  for (const auto& [name, region] : table)
    if (r == name) return region;
  return BodyRegion::Other;
}

mb::Joint make_joint(const JointSpec& j, const std::string& where) {
  if (j.type == "arc_beam") {
    if (j.resistance.model != "none")
      throw InputError({where}, "", "joint '" + j.name + "': an arc_beam's resistance is its beam's axial and bending laws");
    return mb::JointArcBeam(j.beam->arc_length);
  }
  if (j.resistance.model == "locked" || j.type == "fixed") return mb::JointFixed{};
  if (j.type == "ball") return mb::JointBall{};
  if (j.type == "hinge") return mb::JointHinge(j.axis);
  if (j.type == "cardan") return mb::JointCardan(3);
  if (j.type == "flexion_torsion") return mb::JointFlexionTorsion{};
  throw InputError({where}, "", "joint '" + j.name + "': the " + j.type + " joint is not supported by the solver");
}

// A 2-D occupant (SOM-TA 2.2, `planar: xz`) moves in its segment frames' x-z plane: every joint
// turns about y (hinges about ±y, arc beams) or is fixed, with joint frames that keep y. Throws
// the reason otherwise.
void check_planar_joints(const OccupantModelSpec& om) {
  const auto keeps_y = [](const Mat3& R) { return (R * Vec3::UnitY() - Vec3::UnitY()).norm() < 1e-9; };
  for (const SegmentSpec& s : om.segments) {
    if (!s.joint) continue;
    const JointSpec& j = *s.joint;
    const bool in_plane = j.type == "arc_beam" || j.type == "fixed" || j.resistance.model == "locked" ||
                          (j.type == "hinge" && std::abs(std::abs(j.axis.y()) - 1.0) < 1e-9);
    if (!in_plane || !keeps_y(j.R_PJp) || !keeps_y(j.R_BJc))
      throw std::invalid_argument("joint '" + j.name + "' (" + j.type + "): a planar (x-z) occupant needs hinges about y, "
                                  "arc beams or fixed joints, with joint frames that keep y");
  }
}

// The plane stays fixed in W only if the sled never leaves its own x-z plane: no lateral motion,
// no yaw or roll (a pitch turns about the plane's normal).
void check_planar_pulse(const pulse::CrashPulseSpec& p) {
  const auto zero = [](const Table1D& t) {
    return std::all_of(t.y().begin(), t.y().end(), [](double y) { return y == 0.0; });
  };
  if (p.attitude0.roll != 0.0 || p.attitude_rate0[0] != 0.0 || p.attitude_rate0[2] != 0.0 || p.v0_S0.y() != 0.0 ||
      !zero(p.attitude_accel[0]) || !zero(p.attitude_accel[2]) || !zero(p.linear_accel[1]))
    throw std::invalid_argument("a planar (x-z) occupant needs a pulse in the sled's x-z plane: no y motion, no yaw or roll");
}

// The root's joint and its frame: a free body, or for a planar occupant a planar joint in the
// sled's x-z plane at t = 0 through the occupant's position (its y).
std::pair<mb::Joint, mb::Transform> root_joint(const OccupantSpec& spec, const Model& m) {
  if (!spec.model.planar) return {mb::JointFree{}, mb::Transform::Identity()};
  check_planar_joints(spec.model);
  check_planar_pulse(m.pulse.spec());
  const pulse::SledKinematics sled = m.pulse.at(0.0);
  return {mb::JointPlanar{}, mb::Transform(sled.R_WS, sled.p_WSo_W + sled.R_WS * Vec3(0.0, spec.p_SP.y(), 0.0))};
}

// Segment frame G -> body frame B = the child frame of its joint.
struct BodyFrame {
  Mat3 R_GB = Mat3::Identity();
  Vec3 p_GBo = Vec3::Zero();
};

BodyFrame body_frame(const SegmentSpec& s) {
  if (!s.joint) return {};
  return {s.joint->R_BJc, s.joint->p_BJ};
}

}  // namespace

void add_occupant(const OccupantSpec& spec, int index, const std::string& deck_file, Model& m) {
  const OccupantModelSpec& om = spec.model;
  OccupantModel occ;
  occ.name = spec.name;
  occ.model_name = om.name;
  occ.first_body = m.tree.nbody;
  occ.nbody = static_cast<int>(om.segments.size());
  occ.mass = om.total_mass();
  std::vector<BodyFrame> frames;
  for (const SegmentSpec& s : om.segments) frames.push_back(body_frame(s));
  for (size_t i = 0; i < om.segments.size(); ++i) {
    const SegmentSpec& s = om.segments[i];
    const BodyFrame& f = frames[i];
    const Mat3 R_BG = f.R_GB.transpose();
    // Mass centre and inertia in B (I_c rotated from G).
    const Vec3 c_B = R_BG * (s.p_BBcm - f.p_GBo);
    const Mat3 I_B = R_BG * s.inertia_B() * R_BG.transpose();
    const mb::SpatialInertia inertia = mb::SpatialInertia::from_mass_centre(s.mass, c_B, I_B);
    const std::string name = spec.name + "." + s.name;
    try {
      if (s.parent < 0) {
        const auto [joint, X_WP] = root_joint(spec, m);
        m.tree.add_body(name, -1, joint, X_WP, inertia);
      } else {
        const BodyFrame& pf = frames[s.parent];
        // Joint frame on the parent, in the parent's body frame: X_BpJp = X_GpBp⁻¹ · X_GpJp.
        const mb::Transform X_GpBp(pf.R_GB, pf.p_GBo), X_GpJp(s.joint->R_PJp, s.joint->p_PJ);
        m.tree.add_body(name, occ.first_body + s.parent, make_joint(*s.joint, deck_file), X_GpBp.inverse() * X_GpJp,
                        inertia);
      }
    } catch (const std::invalid_argument& e) {
      throw InputError({deck_file}, "occupants[" + std::to_string(index) + "]", e.what());
    }
    occ.segment.push_back(s.name);
    occ.R_BG.push_back(R_BG);
    occ.p_BGo.push_back(-(R_BG * f.p_GBo));
    for (const EllipsoidSpec& e : s.ellipsoids)
      m.ellipsoids.push_back({index, occ.first_body + static_cast<int>(i), spec.name + "." + e.name, s.name,
                              region_of(e.region), R_BG * (e.p_BE - f.p_GBo), R_BG * e.R_BE, e.semi_axes});
  }
  for (const AccelerometerSpec& a : om.accelerometers) {
    const BodyFrame& f = frames[a.segment];
    const Mat3 R_BG = f.R_GB.transpose();
    occ.accelerometers.push_back({spec.name + "." + a.name, occ.first_body + a.segment, R_BG * (a.p_BA - f.p_GBo), R_BG});
  }
  for (const OutputPointSpec& q : spec.output_points) {
    const BodyFrame& f = frames[q.segment];
    occ.output_points.push_back({spec.name + "." + q.name, occ.first_body + q.segment, f.R_GB.transpose() * (q.p_GQ - f.p_GBo),
                                 q.relative_to_sled, q.position, q.velocity, q.acceleration, q.cfc});
  }
  for (const LoadCellSpec& c : om.load_cells) {
    const int child = occ.first_body + c.child_segment;
    const int mount_segment = c.mount_is_child ? c.child_segment : om.segments[c.child_segment].parent;
    const BodyFrame& f = frames[mount_segment];
    const Mat3 R_BG = f.R_GB.transpose();
    // Cell z from the joint centre into the mount segment; x the segment's x made normal to it.
    const SegmentSpec& mount = om.segments[mount_segment];
    const Vec3 p_G_joint = c.mount_is_child ? om.segments[c.child_segment].joint->p_BJ
                                            : om.segments[c.child_segment].joint->p_PJ;
    Vec3 z_G = c.axis ? *c.axis : Vec3(mount.p_BBcm - p_G_joint);
    if (z_G.norm() < 1e-9) z_G = Vec3::UnitZ();
    z_G.normalize();
    Vec3 x_G = Vec3::UnitX() - Vec3::UnitX().dot(z_G) * z_G;
    if (x_G.norm() < 1e-6) x_G = Vec3::UnitY() - Vec3::UnitY().dot(z_G) * z_G;
    x_G.normalize();
    Mat3 R_GL;
    R_GL << x_G, z_G.cross(x_G), z_G;
    occ.load_cells.push_back({spec.name + "." + c.name, child, c.mount_is_child, occ.first_body + mount_segment, R_BG * R_GL});
  }
  // The strap counts where it passes the coronal plane over the top of the shoulder, the lap belt
  // where it passes the midline in front of the pelvis. The right shoulder is the left's mirror in
  // the segment frame (the file's x–z plane is the body's plane of symmetry).
  auto zone = [&](const std::optional<BeltZoneSpec>& z, restraint::BeltZone zone_G, bool mirror) -> std::optional<BeltZoneModel> {
    if (!z) return std::nullopt;
    zone_G.p_low = z->p_low;
    zone_G.p_high = z->p_high;
    if (mirror) zone_G = restraint::mirrored_in_y(zone_G);
    const BodyFrame& f = frames[z->segment];
    const Mat3 R_BG = f.R_GB.transpose();
    const Vec3 span_G = zone_G.p_high - zone_G.p_low;
    const Vec3 fit_G = z->p_fit ? (mirror ? Vec3(z->p_fit->cwiseProduct(Vec3(1, -1, 1))) : *z->p_fit) : zone_G.p_low + 0.5 * span_G;
    return BeltZoneModel{occ.first_body + z->segment,
                         {R_BG * (zone_G.p_low - f.p_GBo), R_BG * (zone_G.p_high - f.p_GBo), R_BG * zone_G.n, R_BG * zone_G.prefer},
                         (fit_G - zone_G.p_low).dot(span_G.normalized())};
  };
  const restraint::BeltZone coronal{Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ()};
  const restraint::BeltZone sagittal{Vec3::Zero(), Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX()};
  occ.shoulder_zone[0] = zone(om.shoulder_zone, coronal, false);
  occ.shoulder_zone[1] = zone(om.shoulder_zone, coronal, true);
  occ.pelvis_zone = zone(om.pelvis_zone, sagittal, false);
  m.occupants.push_back(std::move(occ));
}

namespace {

// A joint's coordinates for the relative rotation R_JpJc (posture input).
void set_joint_rotation(const mb::Joint& joint, const JointSpec& spec, const Mat3& R, double* q) {
  if (std::holds_alternative<mb::JointBall>(joint) || std::holds_alternative<mb::JointFlexionTorsion>(joint)) {
    mb::ball_joint_set_rotation(q, R);
  } else if (std::holds_alternative<mb::JointHinge>(joint)) {
    const Eigen::AngleAxisd aa(R);
    q[0] = aa.angle() * aa.axis().dot(spec.axis);
  } else if (std::holds_alternative<mb::JointArcBeam>(joint)) {
    q[0] = std::atan2(R(0, 2), R(0, 0));  // the bending about y (R = R_y(φ)); the arc keeps its length
  } else if (std::holds_alternative<mb::JointCardan>(joint)) {
    // R = Rx(φ) Ry(θ) Rz(ψ): R(0,2) = sin θ.
    q[1] = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
    q[0] = std::atan2(-R(1, 2), R(2, 2));
    q[2] = std::atan2(-R(0, 1), R(0, 0));
  }
}

// The rotation a joint's coordinates describe (the inverse of set_joint_rotation).
Mat3 joint_rotation(const mb::Joint& joint, const double* q) {
  mb::JointKinematics k;
  std::vector<double> v(static_cast<size_t>(mb::joint_nv(joint)), 0.0);
  mb::joint_calc(joint, q, v.data(), k);
  return k.X_J.R();
}

// Deck or posture angles -> the joint's coordinates, composed after what q holds.
void apply_joint_angles(const mb::Joint& joint, const JointSpec& spec, const Eigen::Vector3d& angles, double* q) {
  if (std::holds_alternative<mb::JointHinge>(joint) || std::holds_alternative<mb::JointArcBeam>(joint)) {
    q[0] += angles[0];  // a hinge's angle, an arc beam's bending
  } else if (std::holds_alternative<mb::JointCardan>(joint)) {
    for (int i = 0; i < 3; ++i) q[i] += angles[i];  // cardan angles are the coordinates themselves
  } else if (!std::holds_alternative<mb::JointFixed>(joint)) {
    set_joint_rotation(joint, spec, joint_rotation(joint, q) * rotation_xyz(angles), q);
  }
}

}  // namespace

void initial_configuration(const Model& m, mb::VecX& q, mb::VecX& v) {
  const mb::Tree& tree = m.tree;
  q = mb::tree_neutral(tree);
  v = mb::VecX::Zero(tree.nv);
  const pulse::SledKinematics sled = m.pulse.at(0.0);
  for (size_t o = 0; o < m.occupants.size(); ++o) {
    const OccupantModel& occ = m.occupants[o];
    const OccupantSpec& spec = m.occupant_specs[o];
    const OccupantModelSpec& om = spec.model;
    const PostureSpec* posture = nullptr;
    if (spec.posture == "initial" && om.initial_posture) posture = &*om.initial_posture;
    if (spec.posture == "reference" && om.reference_posture) posture = &*om.reference_posture;
    // Orientation of each segment frame G in S for an absolute posture (unlisted: the parent's).
    std::vector<Mat3> R_SG(om.segments.size(), Mat3::Identity());
    const Mat3 R_S_root =  // Z-Y′-X″ yaw, pitch, roll, as the aircraft attitude (SOM-TA eq. 6)
        pulse::rotation_from_attitude({spec.orientation[0], spec.orientation[1], spec.orientation[2]});
    for (size_t i = 0; i < om.segments.size(); ++i) {
      const SegmentSpec& s = om.segments[i];
      const int b = occ.first_body + static_cast<int>(i);
      double* qb = q.data() + tree.body_q_adr[b];
      const mb::Joint& joint = tree.body_joint[b];
      if (posture && posture->mode == "absolute") {
        const auto it = posture->segments.find(s.name);
        R_SG[i] = it != posture->segments.end() ? it->second : (s.parent < 0 ? Mat3::Identity() : R_SG[s.parent]);
        if (s.parent >= 0) {
          // Relative rotation of the joint frames: R_JpJc = (R_SGp R_GpJp)ᵀ (R_SGc R_GcJc).
          const Mat3 R_SJp = R_SG[s.parent] * s.joint->R_PJp, R_SJc = R_SG[i] * s.joint->R_BJc;
          set_joint_rotation(joint, *s.joint, R_SJp.transpose() * R_SJc, qb);
        }
      } else if (posture && s.joint) {
        const auto it = posture->joints.find(s.joint->name);
        if (it != posture->joints.end()) apply_joint_angles(joint, *s.joint, it->second, qb);
      }
      if (s.joint) {
        const auto it = spec.joint_angles.find(s.joint->name);
        if (it != spec.joint_angles.end()) apply_joint_angles(joint, *s.joint, it->second, qb);
      }
    }
    // The root: its segment frame at `pelvis` in S with the deck's orientation (after the posture's).
    const int root = occ.first_body;
    const Mat3 R_SB = R_S_root * R_SG[0] * occ.R_BG[0].transpose();
    const Vec3 p_SB = spec.p_SP - R_SB * occ.p_BGo[0];
    const Mat3 R_WB = sled.R_WS * R_SB;
    const Vec3 p_WB = sled.p_WSo_W + sled.R_WS * p_SB;
    double* q_root = q.data() + tree.body_q_adr[root];
    try {
      if (std::holds_alternative<mb::JointPlanar>(tree.body_joint[root])) {
        const mb::Transform& X_WP = tree.body_X_tree[root];
        mb::planar_joint_set_pose(q_root, X_WP.R().transpose() * R_WB, X_WP.R().transpose() * (p_WB - X_WP.p()));
      } else {
        mb::free_joint_set_pose(q_root, R_WB, p_WB);
      }
      set_initial_velocity(m, static_cast<int>(o), R_WB, p_WB, q, v);
    } catch (const std::invalid_argument& e) {
      throw InputError({m.deck_path}, "occupants[" + std::to_string(o) + "]", e.what());
    }
  }
}

namespace {

// SOM-TA's limit stops for one coordinate (see joint_resistance_model.h for the hinge rule).
struct Stops {
  mb::LimitSide upper, lower;
};

Stops limit_stops(const JointSpec& j, double rise) {
  Stops s;
  if (!j.limit_angle || rise <= 0.0) return s;
  const double beta = *j.limit_angle;
  const double ten_degrees = 10.0 * kDegree;
  double start = j.resistance.cubic_start.value_or(beta - ten_degrees);
  const double ref = j.reference_angle;
  if (j.type == "hinge" && ref != 0.0 && beta > ref) {
    // A flexion coordinate: the limit at α = β, the straight limb (α = 0) the lower stop.
    s.upper = {std::max(0.0, start - ref), beta - ref, rise, j.resistance.limit_stiffness.value_or(-1)};
    s.lower = {0.0, ref, rise, j.resistance.limit_stiffness.value_or(-1)};
    s.lower.start_angle = std::max(0.0, ref - ten_degrees);
  } else {
    start = std::clamp(start, 0.0, 0.999 * beta);
    s.upper = {start, beta, rise, j.resistance.limit_stiffness.value_or(-1)};
    s.lower = s.upper;
  }
  return s;
}

// Unit axis from the joint centre to the child's mass centre, in the child body frame.
Vec3 child_axis(const mb::Tree& tree, int b) {
  Vec3 c = tree.body_inertia[b].mass_centre();
  if (c.norm() < 1e-9) c = Vec3::UnitZ();
  return c.normalized();
}

// SOM-TA 2.5.6: exponential laws (eq. 40, damping eqs. 42-44) on the arc's bending and extension.
JointResistanceModel arc_beam_resistance(JointResistanceModel jr, const JointSpec& j, const std::string& deck, size_t o) {
  const auto law = [&](const ExponentialLawSpec& e, const char* which) {
    try {
      return mb::ExponentialSpringDamper(e.A, e.b, e.C0);
    } catch (const std::invalid_argument& x) {
      throw InputError({deck}, "occupants[" + std::to_string(o) + "]", "joint '" + j.name + "': beam " + which + ": " + x.what());
    }
  };
  jr.arc_beam = true;
  jr.coordinates.push_back({jr.q_adr, jr.v_adr, law(j.beam->bending, "bending")});
  jr.coordinates.push_back({jr.q_adr + 1, jr.v_adr + 1, law(j.beam->axial, "axial")});
  return jr;
}

}  // namespace

void add_joint_resistances(const mb::VecX& q, Model& m) {
  const mb::Tree& tree = m.tree;
  mb::TreeData d(tree);
  mb::forward_kinematics(tree, q, mb::VecX::Zero(tree.nv), d);
  for (size_t o = 0; o < m.occupants.size(); ++o) {
    const OccupantModel& occ = m.occupants[o];
    const OccupantModelSpec& om = m.occupant_specs[o].model;
    for (size_t i = 0; i < om.segments.size(); ++i) {
      const SegmentSpec& s = om.segments[i];
      if (!s.joint) continue;
      const ResistanceSpec& r = s.joint->resistance;
      const int b = occ.first_body + static_cast<int>(i);
      const mb::Joint& joint = tree.body_joint[b];
      JointResistanceModel jr;
      jr.joint = occ.name + "." + s.joint->name;
      jr.body = b;
      jr.q_adr = tree.body_q_adr[b];
      jr.v_adr = tree.body_v_adr[b];
      if (std::holds_alternative<mb::JointArcBeam>(joint)) {
        m.resistances.push_back(arc_beam_resistance(std::move(jr), *s.joint, m.deck_path, o));
        continue;
      }
      if (r.model == "none" || r.model == "locked" || std::holds_alternative<mb::JointFixed>(joint)) continue;
      const bool ball = std::holds_alternative<mb::JointBall>(joint);
      const bool hinge = std::holds_alternative<mb::JointHinge>(joint);
      const int ncoord = mb::joint_nv(joint);
      const auto fail = [&](const std::string& why) {
        throw InputError({m.deck_path}, "occupants[" + std::to_string(o) + "]", "joint '" + s.joint->name + "': " + why);
      };
      // SOM-TA / SAE J963 hold torque: the joint just holds its distal chain at hold_g.
      const double hold = r.friction_torque ? *r.friction_torque
                          : r.hold_g        ? mb::somta_hold_torque(tree, d, b, *r.hold_g)
                                            : 0.0;
      if (r.model == "somta_dummy" || r.model == "somta_human") {
        const bool dummy = r.model == "somta_dummy";
        const double rise = std::max(0.0, r.limit_torque.value_or(0.0) - (dummy ? hold : 0.0));
        const Stops stops = limit_stops(*s.joint, rise);
        if (ball) {
          mb::BallJointResistanceParams p;
          p.axis_child_C = child_axis(tree, b);
          p.axis_parent_P = tree.body_X_tree[b].R() * p.axis_child_C;
          p.R_PC_reference = tree.body_X_tree[b].R();
          p.bending.hold_torque = dummy ? hold : 0.0;
          p.bending.damping = r.damping;
          p.bending.upper = stops.upper;
          jr.cone.emplace(p);
        } else {
          for (int k = 0; k < ncoord; ++k) {
            CoordinateResistance c{jr.q_adr + k, jr.v_adr + k, mb::LinearSpringDamper{}};
            if (dummy) {
              mb::SomtaDummyJointParams p;
              p.hold_torque = hold;
              p.damping = r.damping;
              if (hinge) p.upper = stops.upper, p.lower = stops.lower;
              c.law = mb::SomtaDummyJoint(p);
            } else {
              mb::SomtaHumanJointParams p;
              p.damping = r.damping;
              p.tone_torque = r.muscle_tone.value_or(0.0);
              if (r.release_angle) p.tone_breakaway = *r.release_angle;
              if (hinge) p.upper = stops.upper, p.lower = stops.lower;
              c.law = mb::SomtaHumanJoint(p);
            }
            jr.coordinates.push_back(std::move(c));
          }
        }
      } else if (r.model == "linear") {
        const bool three = ball || std::holds_alternative<mb::JointFlexionTorsion>(joint);
        if (three && r.friction > 0.0) fail("linear resistance with friction needs a hinge or cardan joint");
        if (three) {
          jr.ball_linear = mb::LinearSpringDamper(r.stiffness, r.damping, 0.0);
        } else {
          for (int k = 0; k < ncoord; ++k) {
            if (r.friction > 0.0) {
              // k·x + c·ẋ + Coulomb friction: the tabulated law with a straight loading line.
              mb::TabulatedDofParams p;
              p.loading = Table1D({-1.0, 1.0}, {-r.stiffness, r.stiffness}, Table1D::Outside::Linear);
              p.damping = r.damping;
              p.friction = r.friction;
              jr.coordinates.push_back({jr.q_adr + k, jr.v_adr + k, mb::TabulatedDof(p)});
            } else {
              jr.coordinates.push_back({jr.q_adr + k, jr.v_adr + k, mb::LinearSpringDamper(r.stiffness, r.damping, 0.0)});
            }
          }
        }
      } else if (r.model == "tabulated") {
        if (!std::holds_alternative<mb::JointCardan>(joint)) fail("tabulated resistance needs a cardan joint");
        for (const DofResistanceSpec& dof : r.dofs) {
          mb::TabulatedDofParams p;
          p.loading = dof.loading;
          p.unloading = dof.unloading;
          p.damping = dof.damping;
          p.friction = dof.friction;
          jr.coordinates.push_back({jr.q_adr + dof.dof, jr.v_adr + dof.dof, mb::TabulatedDof(p)});
        }
      } else if (r.model == "flexion_torsion") {
        if (!std::holds_alternative<mb::JointFlexionTorsion>(joint) && !ball)
          fail("flexion_torsion resistance needs a flexion_torsion or ball joint");
        mb::TabulatedDofParams flexion, torsion;
        flexion.loading = *r.flexion;
        torsion.loading = *r.torsion;
        jr.flexion_torsion.emplace(flexion, torsion, r.damping, r.friction);
      }
      m.resistances.push_back(std::move(jr));
    }
  }
}

}  // namespace sim::solver
