#pragma once
// The solver's Model: every parameter of a run, built once from a DeckSpec and never changed
// (MuJoCo's mjModel). One Model drives any number of States. Arrays are named object-then-
// property with counts n<object>; frames follow the Drake monogram (p_WB, R_SB ...).
//
//   W  inertial frame, z up            S  sled/aircraft frame (pulse)
//   B  a segment's body frame (= the child frame of its joint, origin at the joint centre)
//   G  a segment's frame as the occupant file gives it (mass centre or joint, per file)
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/airbag/bag_geometry.h"
#include "sim/airbag/gas_bag.h"
#include "sim/contact/contact_pair.h"
#include "sim/contact/exponential_cushion.h"
#include "sim/contact/finite_plane.h"
#include "sim/contact/foam_sphere.h"
#include "sim/contact/spring_damper_contact.h"
#include "sim/contact/tabulated_contact.h"
#include "sim/contact/triangle_mesh.h"
#include "sim/core/recording.h"
#include "sim/criteria/regulation.h"
#include "sim/multibody/tree.h"
#include "sim/pulse/crash_pulse.h"
#include "sim/restraint/belt_zone.h"
#include "sim/restraint/segment_belt.h"
#include "sim/solver/wsu_airbag_model.h"
#include "sim/restraint/somta_restraint.h"
#include "sim/solver/joint_resistance_model.h"
#include "sim/solver/seat_coupling.h"
#include "sim/spec/deck_spec.h"

namespace sim::solver {

// A virtual accelerometer (reads a − g in the segment's axes, as a sensor does).
struct AccelerometerModel {
  std::string channel;          // "center.head"
  int body = 0;                 // tree body
  Eigen::Vector3d p_BA;         // m, in B
  Eigen::Matrix3d R_BG;         // segment axes G in B (the channel's axes)
};

// A body point whose motion is written as channels (sim/solver/output_points.h).
struct OutputPointModel {
  std::string channel;          // "center.knee_left"
  int body = 0;                 // tree body
  Eigen::Vector3d p_BQ;         // m, in B
  bool relative_to_sled = true; // sled: relative to S, in S axes; world: in W
  bool position = true, velocity = true, acceleration = true;
  int cfc = 0;                  // SAE J211 class applied after the run; 0: as solved
};

// A load cell across a joint: the force and moment the mount segment exerts on the other side,
// about the joint centre, in the cell axes L (z from the joint into the mount segment), so that
// Fz is positive in tension (SAE J211).
struct LoadCellModel {
  std::string channel;          // "center.lumbar"
  int joint_body = 0;           // the child body of the joint (whose RNEA force is the joint force)
  bool mount_is_child = true;
  int mount_body = 0;
  Eigen::Matrix3d R_BL;         // cell axes in the mount body frame
};

// The seat-pan accelerometer under an occupant (seat_pan.h): an FE seat node, or a fixed point of
// a rigid seat's pan.
struct SeatPanModel {
  int fe_node = -1;                                 // FE node index; < 0: the fixed point p_S
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();    // rigid pan: the point in S, m
};

// A zone of a segment a belt must stay on (restraint/belt_zone.h), in the segment's body frame.
struct BeltZoneModel {
  int body = 0;                 // tree body
  restraint::BeltZone zone_B;   // landmarks, section-plane normal and preferred side, in B
  double fit_along = 0.0;       // m from the low landmark: where the belt is worn at the start
};

struct OccupantModel {
  std::string name;             // "center"
  std::string model_name;       // "hybrid3-50th"
  int first_body = 0, nbody = 0;
  std::vector<std::string> segment;     // (nbody) segment names
  std::vector<Eigen::Matrix3d> R_BG;    // (nbody) segment axes in the body frame
  std::vector<Eigen::Vector3d> p_BGo;   // (nbody) segment frame origin in the body frame, m
  std::vector<AccelerometerModel> accelerometers;
  std::vector<LoadCellModel> load_cells;
  std::vector<OutputPointModel> output_points;
  std::optional<SeatPanModel> seat_pan;  // none: no seat-pan channels
  std::optional<BeltZoneModel> shoulder_zone[2];  // left, right (the file's mirrored); none: not assessed
  std::optional<BeltZoneModel> pelvis_zone;
  double mass = 0.0;            // kg
};

struct EllipsoidModel {
  int occupant = 0;
  int body = 0;
  std::string name;             // "center.head"
  std::string segment;
  BodyRegion region = BodyRegion::Other;
  Eigen::Vector3d p_BE;         // centre in B, m
  Eigen::Matrix3d R_BE;
  Eigen::Vector3d semi_axes;    // m
};

// Where a surface or anchor is fixed.
struct Attachment {
  enum class To { Sled, Ground } to = To::Sled;
};

// A cushion's contact face: its rigid base raised by the zero-load thickness along the normal.
inline contact::FinitePlane cushion_face(contact::FinitePlane base, double thickness) {
  base.p_WO += thickness * base.n_W;
  return base;
}

struct SurfaceModel {
  std::string name;
  SurfaceKind kind = SurfaceKind::Plane;
  Attachment attached;
  std::optional<contact::FinitePlane> plane_F;  // in the attachment frame (S or W)
  int mesh = -1;                                // index into Model::meshes
  std::optional<std::array<int, 4>> quad;       // FE seat nodes (r0, r1, f0, f1 = P1, P2, P4, P3) carrying it
  Eigen::Vector3d p_FM = Eigen::Vector3d::Zero();  // mesh placement in the attachment frame
  double thickness = 0.0;                       // zero-load cushion thickness, m
  double overhang = 0.0;                        // m, the face's reach beyond its corners
  int break_over = -1;                          // turns with this seat back in front (Model::break_overs), or -1
};

// A seat back in front that breaks over (break_over.h; seat_in_front.h): its surfaces turn about
// the line through pivot_F along y of the attachment frame (S) once the moment of their contacts'
// forces about it exceeds `moment`. Channels seat_in_front.<name>.moment and .angle.
struct BreakOverModel {
  std::string name;                             // "front1"
  Attachment attached;
  Eigen::Vector3d pivot_F = Eigen::Vector3d::Zero();  // m, in the attachment frame
  double moment = 0.0;                          // break-over moment M_b, N·m
  std::vector<int> surfaces;                    // the surfaces that turn
  std::vector<int> contacts;                    // the contacts on them
};

using ContactPairVariant =
    std::variant<contact::ContactPair<contact::ExponentialCushion>, contact::ContactPair<contact::TabulatedContact>,
                 contact::ContactPair<contact::FoamSphereContact>, contact::ContactPair<contact::SpringDamperContact>>;

struct ContactModel {
  std::string name;             // "center.pelvis/seat_pan_1"
  std::string channel;          // "center.cushion.seat_pan_1" or "center.contact.floor"
  int ellipsoid = 0;            // A: occupant side
  int surface = -1;             // B: a surface, or
  int other = -1;               //    another ellipsoid
  ContactPairVariant pair;
  bool predict_impact = false;
};

struct BeltModel {
  BeltModel(std::string n, int occ, restraint::SomtaRestraint r) : name(std::move(n)), occupant(occ), restraint(std::move(r)) {}
  std::string name;
  int occupant = 0;
  restraint::SomtaRestraint restraint;
  Eigen::Vector3d p_SA1 = Eigen::Vector3d::Zero(), p_SA2 = Eigen::Vector3d::Zero();  // anchors in their frames, m
  Eigen::Vector3d p_SA3_left = Eigen::Vector3d::Zero(), p_SA3_right = Eigen::Vector3d::Zero();
  Attachment attached;          // all anchors share it (sled or ground)
  std::array<int, 4> anchor_node{-1, -1, -1, -1};  // A1, A2, A3 left, A3 right: FE seat node index, or -1
  std::array<Eigen::Vector3d, 4> anchor_arm{};     // from that node at t0, in S, m
  int lower_torso = -1, upper_torso = -1;  // ellipsoid indices
  double width = 0.05;          // m
  bool has_shoulder = false;
  std::vector<std::string> straps;  // shoulder straps, in the restraint's order: shoulder_left, shoulder_right
};

// A MADYMO multi-segment belt (madymo-hybrid3.md §7; restraint::SegmentBelt): straight segments
// between the points of its path, each an anchor (sled, ground or seat node) or a point fixed on a
// body where the webbing crosses it (MADYMO's body points). The body points are found when the
// belts are fitted after seating: the point of the body's contact ellipsoid facing the straight
// line between its path neighbours. Material slips through the junctions (capstan rule) and pays
// out of the retractor at the first point.
struct MultiBeltPoint {
  std::string name;                              // anchor name or occupant.ellipsoid
  int ellipsoid = -1;                            // a body point on this ellipsoid, or an anchor:
  Attachment attached;                           //   in the sled or ground frame,
  Eigen::Vector3d p_FA = Eigen::Vector3d::Zero();  //   at this point of that frame (m),
  int node = -1;                                 //   or carried by this FE seat node
  Eigen::Vector3d arm = Eigen::Vector3d::Zero();   //   at this arm from it at t0 (S, m)
};

struct MultiBeltModel {
  MultiBeltModel(std::string n, int occ, restraint::SegmentBelt b) : name(std::move(n)), occupant(occ), belt(std::move(b)) {}
  std::string name;
  int occupant = 0;
  restraint::SegmentBelt belt;
  std::vector<MultiBeltPoint> path;  // (nsegment + 1), the retractor's anchor first
  double width = 0.05;               // m
};

// A uniform-pressure gas bag (sim/airbag) fixed in the sled or ground frame, pushing on the
// occupant ellipsoids it may touch. Its reaction on the sled is not applied (the sled moves as the
// pulse prescribes).
struct AirbagModel {
  std::string name;             // "driver"; channels airbag.<name>.*
  Attachment attached;
  int belt = -1;                // index into Model::belts: riding its lap line (airbag_mount.h), else `attached`
  Eigen::Vector3d p_FO = Eigen::Vector3d::Zero();  // centre of the unfolded bag in its frame, m
  airbag::BagShape shape;       // axes along its frame's
  airbag::GasBagParams gas;
  std::vector<int> ellipsoids;  // the ellipsoids it may touch
  double deploy_time = std::numeric_limits<double>::infinity();          // s
  double deploy_acceleration = std::numeric_limits<double>::infinity();  // m/s², |a| of the sled
  double deploy_delay = 0.0;    // s
};

// A discrete nonlinear spring between two points (discrete_spring.h): the deformation x is the
// stretch L − L0 (tension) or the shortening L0 − L (compression), the force F(x, ẋ) the
// tabulated law's, never negative.
struct SpringModel {
  std::string name;
  int body[2] = {-1, -1};       // tree body of each end; −1: the sled
  Eigen::Vector3d p[2];         // each end in its body frame B, or in S for the sled, m
  bool compression = false;
  contact::TabulatedContact law;
  std::optional<double> free_length;  // m; absent: the distance when the pulse starts
};

// A belt anchor whose load the structure checks follow (structure_envelope.h).
struct AnchorLoadPoint {
  std::string name;             // "<belt>.<anchor>"
  int belt = -1;                // index into Model::belts, or
  int multi_belt = -1;          //   into Model::multi_belts
  int slot = -1;                // belts: 0 A1, 1 A2, 2 A3 left, 3 A3 right; multi_belts: path index
  LoadAllowableSpec allowable;
};

struct Model {
  std::string title;
  UnitSystem deck_units = UnitSystem::SI;
  mb::Tree tree;                // every occupant, one free root each
  std::vector<OccupantModel> occupants;
  std::vector<JointResistanceModel> resistances;
  std::vector<EllipsoidModel> ellipsoids;
  std::vector<SurfaceModel> surfaces;
  std::vector<contact::TriangleMesh> meshes;
  std::vector<SceneMesh> scene_meshes;  // the same meshes for the renderer
  std::vector<ContactModel> contacts;
  std::vector<BeltModel> belts;
  std::vector<MultiBeltModel> multi_belts;
  std::vector<AirbagModel> airbags;
  std::vector<SpringModel> springs;
  std::vector<BreakOverModel> break_overs;
  std::vector<WsuAirbagModel> wsu_airbags;  // the HSRI supplement's Wayne State bags
  std::vector<AnchorLoadPoint> anchors;   // every belt anchor, belts in deck order
  std::optional<SeatCouplingModel> seat;  // the FE seat, when the deck has one
  bool rigid_seat = false;                // the deck's seat is rigid places (planes), not a structure
  pulse::CrashPulse pulse{pulse::CrashPulseSpec{}};
  std::map<std::string, std::string> pulse_facts;  // for the manifest
  SolverSpec solver;
  OutputSpec output;
  std::string regulation;
  Regulation rule = find_regulation("none");  // the deck's rule with its own requirements added (build_model)
  bool dual_upper_torso_straps = false;
  std::vector<OccupantSpec> occupant_specs;  // for the initial state
  std::string deck_path, deck_hash;
};

}  // namespace sim::solver
