#pragma once
// A deck after loading: every value validated and in SI, every reference resolved. This is what
// the solver's model builder reads; nothing in it refers to YAML. Each struct mirrors one schema
// in deck_schema.cpp (docs/deck.md lists the keys, units and defaults).
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/decimal_mark.h"
#include "sim/core/error.h"
#include "sim/core/test_channel_map.h"
#include "sim/core/table.h"
#include "sim/core/units.h"
#include "sim/core/view.h"

namespace sim {

struct FrictionSpec {
  double coefficient = 0.0;          // μ, 1
  double slip_speed = 12 * kInch;    // v_lim, m/s
};

struct LawSpec {
  std::string type;                  // exponential | tabulated | foam | linear
  double A = 0.0;                    // N
  double b = 0.0;                    // 1/m
  double C0 = 0.0;                   // N*s/m
  double stiffness = 0.0;            // N/m
  double damping = 0.0;              // N*s/m
  std::optional<Table1D> loading;    // N against m
  std::optional<Table1D> unloading;  // N against m
  std::optional<double> hysteresis_slope;   // N/m
  double crush_stress = 0.0;         // Pa
  double thickness = 0.0;            // m
  std::optional<double> backing_stiffness;  // N/m
  std::optional<double> radius;      // m
  double yield_strain = 0.03, densification_strain = 0.76;  // foam ε₁, ε₂
  double densification_modulus = 0.0;                       // foam E₃, Pa
  std::optional<double> foam_unloading_slope;               // N/m
};

struct DofResistanceSpec {
  int dof = 0;                       // 0 φ (x), 1 θ (y′), 2 ψ (z″)
  Table1D loading;                   // N*m against rad
  std::optional<Table1D> unloading;  // N*m against rad
  double damping = 0.0;              // N*m*s/rad
  double friction = 0.0;             // N*m
};

struct ResistanceSpec {
  std::string model = "none";        // none | linear | tabulated | flexion_torsion | somta_dummy | somta_human | locked
  double stiffness = 0.0;            // N*m/rad (linear)
  double damping = 0.0;              // N*m*s/rad
  double friction = 0.0;             // N*m, Coulomb
  std::vector<DofResistanceSpec> dofs;      // tabulated
  std::optional<Table1D> flexion, torsion;  // flexion_torsion: N*m against rad
  std::optional<double> friction_torque;    // somta_dummy M_D, N*m
  std::optional<double> hold_g;             // somta_dummy: size M_D to hold this many g
  std::optional<double> cubic_start;        // rad
  std::optional<double> limit_torque;       // N*m
  std::optional<double> limit_stiffness;    // N*m/rad
  std::optional<double> muscle_tone;        // N*m
  std::optional<double> release_angle;      // rad
};

struct ExponentialLawSpec {
  double A = 0.0;                    // N or N*m
  double b = 0.0;                    // 1/m or 1/rad
  double C0 = 0.0;                   // N*s/m or N*m*s/rad
};

struct ArcBeamSpec {
  double arc_length = 0.0;           // m
  double offset_parent = 0.0;        // m (e1, e2)
  double offset_child = 0.0;         // m (e2, e3)
  ExponentialLawSpec axial, bending;
};

struct JointSpec {
  std::string name;
  int number = 0;
  std::string type;                  // ball | hinge | cardan | flexion_torsion | fixed | arc_beam | free
  Eigen::Vector3d p_PJ{0, 0, 0};     // joint centre in the parent frame, m
  Eigen::Vector3d p_BJ{0, 0, 0};     // joint centre in the child frame, m
  Eigen::Matrix3d R_PJp = Eigen::Matrix3d::Identity();  // joint frame on the parent
  Eigen::Matrix3d R_BJc = Eigen::Matrix3d::Identity();  // joint frame on the child
  Eigen::Vector3d axis{0, 1, 0};     // hinge axis in the joint frames, unit
  std::string coordinate;
  double reference_angle = 0.0;      // rad
  std::optional<double> limit_angle; // rad
  ResistanceSpec resistance;
  std::optional<ArcBeamSpec> beam;
};

struct EllipsoidSpec {
  std::string name;
  std::string shape = "ellipsoid";   // ellipsoid | sphere | cylinder
  Eigen::Vector3d p_BE{0, 0, 0};     // centre in the segment frame, m
  Eigen::Vector3d semi_axes{1, 1, 1};  // m (a sphere: r, r, r; a cylinder: r, r, half length)
  Eigen::Matrix3d R_BE = Eigen::Matrix3d::Identity();
  double degree = 2.0;
  std::optional<Table1D> stiffness;  // N against m
  std::string region = "other";
};

struct SegmentSpec {
  std::string name;
  int number = 0;
  int parent = -1;                   // index into OccupantModelSpec::segments, -1 root
  double mass = 0.0;                 // kg
  Eigen::Vector3d p_BBcm{0, 0, 0};   // mass centre in the segment frame, m
  Eigen::Vector3d inertia{0, 0, 0};  // principal moments about the mass centre, kg*m^2
  Eigen::Vector3d inertia_products{0, 0, 0};  // Ixy, Ixz, Iyz, kg*m^2
  Eigen::Matrix3d R_BI = Eigen::Matrix3d::Identity();  // inertia axes in the segment frame
  std::optional<double> length;      // m
  std::optional<JointSpec> joint;    // absent for the root
  std::vector<EllipsoidSpec> ellipsoids;
  bool assumed = false;
  std::string note;

  // Inertia tensor about the mass centre in segment axes, kg*m^2.
  Eigen::Matrix3d inertia_B() const;
};

struct AccelerometerSpec {
  std::string name;
  int segment = 0;                   // index into segments
  Eigen::Vector3d p_BA{0, 0, 0};     // m
};

// A load cell across a joint (lumbar, upper neck, femur): channels of the force and moment the
// mount segment exerts on the other side, in cell axes with z from the joint into the mount.
struct LoadCellSpec {
  std::string name;                  // "lumbar", "neck", "femur_left"
  int child_segment = 0;             // the joint's child segment
  bool mount_is_child = true;        // the cell sits in the child (else in the parent)
  std::optional<Eigen::Vector3d> axis;  // z in the mount segment frame (absent: toward its mass centre)
};

// A stretch of a segment's surface a belt must stay on (14 CFR 25.562(c)(3), (c)(4);
// restraint/belt_zone.h): from the landmark at its lower edge to the one at its upper edge, in
// the segment frame, m. The shoulder zone is the left shoulder's (the right is its mirror).
struct BeltZoneSpec {
  int segment = 0;                   // index into segments
  Eigen::Vector3d p_low{0, 0, 0};    // neck side / top of the thighs
  Eigen::Vector3d p_high{0, 0, 0};   // shoulder tip / iliac crest
  std::optional<Eigen::Vector3d> p_fit;  // where the belt is worn at the start (absent: midway)
};

struct PostureSpec {
  std::string mode = "joint";        // joint | absolute
  Eigen::Vector3d root_position{0, 0, 0};           // m, in S
  std::map<std::string, Eigen::Matrix3d> segments;  // absolute: R_SB
  std::map<std::string, Eigen::Vector3d> joints;    // joint: angles, rad (hinge in x)
};

// A point of a segment whose motion a run writes as channels (occupants[i].output_points;
// sim/solver/output_points.h): <occ>.<name>.position|velocity|accel.{x,y,z}.
struct OutputPointSpec {
  std::string name;
  int segment = 0;                   // index into the occupant model's segments
  Eigen::Vector3d p_GQ{0, 0, 0};     // m, in the segment frame
  bool relative_to_sled = true;      // sled: motion relative to S, in S axes; world: in W
  bool position = true, velocity = true, acceleration = true;
  int cfc = 0;                       // SAE J211 class the channels are filtered at after the run; 0: as solved
};

struct OccupantModelSpec {
  std::string name;
  std::string description;
  std::string source;
  std::filesystem::path file;        // where it was read (empty when inline)
  std::string kind = "dummy";        // dummy | human
  bool planar = false;               // SOM-TA 2-D model: motion in the x-z plane
  std::optional<double> stated_total_mass;  // kg
  std::vector<SegmentSpec> segments;
  std::vector<AccelerometerSpec> accelerometers;
  std::vector<LoadCellSpec> load_cells;
  std::optional<BeltZoneSpec> shoulder_zone, pelvis_zone;  // absent: the belt's position is not assessed
  std::optional<PostureSpec> reference_posture, initial_posture;
  std::vector<std::string> corrections;
  bool assumed = false;

  double total_mass() const;
  int find_segment(const std::string& name) const;  // -1 when absent
};

struct OccupantSpec {
  std::string name;
  std::string model_name;            // standard name, file or "inline"
  OccupantModelSpec model;
  int place = 1;
  std::optional<int> seat_pan_node;  // fe seat: node id of the seat-pan accelerometer (absent: none)
  Eigen::Vector3d p_SP{0, 0, 0};     // root origin in the sled frame, m
  Eigen::Vector3d orientation{0, 0, 0};  // root yaw, pitch, roll in S, rad
  std::string posture;               // reference | initial
  std::map<std::string, Eigen::Vector3d> joint_angles;  // rad; a hinge's angle in x
  Eigen::Vector3d v_SP{0, 0, 0};     // initial velocity of the root origin relative to the sled, in S, m/s
  Eigen::Vector3d w_SP{0, 0, 0};     // initial angular velocity of the root relative to the sled, in S, rad/s
  // Initial joint rates by joint name, rad/s: a hinge's or arc beam's angle rate in x; for 3-DOF
  // joints the child segment's angular velocity relative to its parent, in the child's segment axes.
  std::map<std::string, Eigen::Vector3d> joint_rates;
  std::vector<OutputPointSpec> output_points;
  std::string seating = "settle";
  double seating_duration = 1.0;     // s
  double seating_residual_speed = 0.002;  // m/s
};

// Design allowables of a material (MMPDS-style Fty, Ftu, e), for the margins of safety; distinct
// from the stress-strain curve the solver uses (yield1 ... tangent2). Empty: not given, so the
// checks that need it are "not assessed".
struct AllowablesSpec {
  std::optional<double> yield;       // Pa (Fty)
  std::optional<double> ultimate;    // Pa (Ftu)
  std::optional<double> elongation;  // strain at break, 1 (e)
  std::string basis;                 // where the values come from, e.g. "MMPDS A-basis" or "ASSUMED"
};

struct MaterialSpec {
  std::string name;
  double E = 0.0, G = 0.0;           // Pa
  std::optional<double> yield1, tangent1, yield2, tangent2;  // Pa
  double density = 2700.0;           // kg/m^3
  AllowablesSpec allowables;
  // Rupture law of its beams (sim/fe/rupture.h): none, or open at the allowable's elongation
  // (strain) or ultimate (stress).
  std::string rupture = "none";      // none | elongation | ultimate
};

// A fitting at an element end (a joint, a pin, a bolted lug): its allowable load (magnitude of
// the end force), the fitting factor on the load, and whether reaching it breaks the end.
struct FittingSpec {
  double allowable_load = 0.0;  // N
  double fitting_factor = 1.0;
  bool breaks = false;
};

// What an attachment (a seat support on the floor track, a belt anchor) may carry: its allowable
// load (magnitude of the load vector) and the fitting factor the load is multiplied by first.
struct LoadAllowableSpec {
  std::optional<double> load;  // N; empty: not given
  double fitting_factor = 1.0;
};

struct SectionSpec {
  std::string name;
  std::string shape;                 // tube | rect_tube | round | rect | general
  double diameter = 0, thickness = 0, width = 0, depth = 0;  // m
  double area = 0, Iy = 0, Iz = 0, J = 0, cy = 0, cz = 0;    // m^2, m^4, m
  bool local_buckling = false;
};

struct NodeSpec {
  int id = 0;
  Eigen::Vector3d p_SN{0, 0, 0};     // m
  double mass = 0.0;                 // kg
  bool record = false;               // displacement channels
};

struct ElementSpec {
  int id = 0;
  int node_i = 0, node_j = 0;        // node ids
  std::string section, material;
  int reference_node = 0;
  std::string release_i = "000000", release_j = "000000";
  bool elastic = false;              // SOM-TA flag 1: no yield, no local buckling
  std::array<std::optional<FittingSpec>, 2> fitting;  // at end i, end j
};

struct SupportSpec {
  int node = 0;
  std::string fixed = "111111";
  Eigen::Vector3d displacement{0, 0, 0};  // m
  Eigen::Vector3d rotation{0, 0, 0};      // rad
  double warp_duration = 0.1;             // s
  LoadAllowableSpec allowable;            // the fitting on the floor track
};

// An applied nodal load on the FE seat (seat-only analyses: a test load brought in at a node).
struct SeatLoadSpec {
  int node = 0;
  int dof = 0;    // 0..2 force along x y z, 3..5 moment about x y z (seat axes)
  Table1D value;  // N or N·m against the run's time t (s); held before the first point
};

// A seat-only static analysis to collapse (14 CFR 25.561 ultimate loads through a body block):
// the reference loads scaled by an unknown factor λ while one DoF is driven to `to` in `steps`
// equal increments (displacement control, which passes the limit point).
struct StaticCollapseSpec {
  struct Load {
    int node = 0;
    int dof = 0;         // 0..2 force along x y z, 3..5 moment about x y z (seat axes)
    double value = 0.0;  // N or N·m at λ = 1
  };
  std::vector<Load> loads;
  int control_node = 0;
  int control_dof = 0;   // 0..2: translation along x y z
  double to = 0.0;       // m, the control DoF's displacement at the end of the first leg
  std::vector<double> then_to;  // m, the ends of further legs (back: unloading), `steps` increments each
  int steps = 50;
};

// After the run the seat is unloaded to rest (springback) and these nodes' permanent displacement
// from their place at t = 0 is judged against the deck's limits (14 CFR 25.562(c)(8); AC 25.562-1B).
struct PermanentSetSpec {
  struct Point {
    std::string name;                // "seat-pan reference point"
    int node = 0;                    // node id
    std::string direction = "magnitude";  // x | y | z (signed component, judged by its size) | magnitude
    std::optional<double> limit;     // m; empty: reported only
  };
  std::vector<Point> points;
  int unload_steps = 10;             // load decrements from the final load to none
};

struct AbsorberSpec {
  int element = 0;
  std::string type = "constant";
  std::optional<double> load;        // N
  std::optional<Table1D> curve;      // N against m
  std::optional<double> stiffness;   // N/m
  std::optional<double> max_stroke;  // m
  double stroke_hardening = 0.01;    // slope while stroking / elastic stiffness
};

struct RigidPlaceSpec {
  int place = 1;
  double pan_height = 0, pan_angle = 0, back_x = 0, back_angle = 0;  // m, rad
  double width = 0.45, center_y = 0, pan_depth = 0.5, back_height = 0.8;  // m
};

struct SeatSpec {
  std::string type;                  // rigid | fe | "" (no seat)
  std::string name;
  std::vector<RigidPlaceSpec> places;
  std::vector<MaterialSpec> materials;
  std::vector<SectionSpec> sections;
  std::vector<NodeSpec> nodes;
  std::vector<ElementSpec> elements;
  std::vector<SupportSpec> supports;
  std::vector<AbsorberSpec> absorbers;
  std::vector<SeatLoadSpec> loads;
  std::string coupling = "quasi_static";
  std::string solve_start = "extrapolated";  // extrapolated | last
  double mass_damping = 0.0;                 // 1/s, coupling: dynamic
  std::optional<StaticCollapseSpec> static_collapse;  // a static analysis instead of the time history
  std::optional<PermanentSetSpec> permanent_set;
};

struct SurfaceSpec {
  std::string name;
  std::string kind = "plane";
  std::vector<Eigen::Vector3d> corners;   // 3 corners in S, m (empty for a mesh)
  std::filesystem::path mesh;             // absolute path, or empty
  double mesh_scale = 1.0;
  Eigen::Vector3d mesh_offset{0, 0, 0};   // m
  double thickness = 0.0;                 // m
  double overhang = 0.0;                  // m, beyond the corners on every side
  std::string attached_to = "sled";       // sled | ground
  std::vector<int> seat_nodes;            // 4 FE node ids carrying the surface (P1..P4), or empty
};

// SOM-TA's seat-in-front surfaces (4.1.7, figure 25; docs/seat-in-front.md): the row ahead's
// seat backs, placed by the row pitch from this row's seat-back pivot, each a set of finite planes
// with force laws, touched by every listed occupant ellipsoid with impact prediction. Lengths m,
// angles rad, in S (x forward, z up).
struct SeatInFrontSpec {
  double pitch = 0.0;                        // row pitch: from this row's back pivot to the next's
  Eigen::Vector3d pivot{0, 0, 0};            // this row's seat-back pivot (hinge line) in S
  std::vector<double> backs_y;               // centre y of each seat back in front (empty: pivot y)
  double back_angle = 0.0;                   // the back's lean aft of vertical
  double back_height = 0.0;                  // pivot to top, along the back
  double back_depth = 0.0;                   // fore-aft thickness of the back at its top
  double rear_offset = 0.0;                  // pivot to the rear face, normal to the back
  double width = 0.0;                        // of each back
  double tray_bottom = 0.0, tray_top = 0.0;  // the stowed tray table, along the back from the pivot
  double frame_depth = 0.0;                  // the pan frame's rear face, down from the pivot
  double armrest_width = 0.0;                // rear end faces of the armrests beside each back
  double armrest_bottom = 0.0, armrest_top = 0.0;  // their heights above the pivot
  LawSpec law;                               // every surface's law ...
  std::map<std::string, LawSpec> laws;       // ... unless given here by part name
  std::vector<std::string> bodies;           // occupant.ellipsoid that may touch them
  std::optional<double> break_over_moment;   // N·m about the pivot; absent: the back never yields
};

struct ContactSpec {
  std::string name;
  std::vector<std::string> bodies;   // occupant.ellipsoid, expanded (no wildcards)
  std::string surface;               // or empty
  std::vector<std::string> other;    // ellipsoid-ellipsoid partners, expanded
  LawSpec law;
  std::optional<FrictionSpec> friction;
  bool predict_impact = false;
};

struct AnchorSpec {
  Eigen::Vector3d p_SA{0, 0, 0};     // m
  std::string attached_to = "sled";
  LoadAllowableSpec allowable;
};

struct BeltSpec {
  std::string name;
  std::string occupant;
  std::string type;                  // lap | shoulder_left | shoulder_right | harness | multi
  std::map<std::string, AnchorSpec> anchors;
  std::vector<std::string> path;
  double buckle_offset = 0.0;        // m
  double width = 0.05;               // m
  Table1D webbing;                   // N against strain
  std::optional<double> unloading_slope;  // N per unit strain
  double slack = 0.0;                // m
  double chest_friction = 0.0;
  double slip_friction = 0.3;
  struct Retractor {
    std::string at;
    std::optional<double> lock_time;       // s
    double lock_acceleration = 0.7 * kStandardGravity;  // m/s^2
    std::optional<Table1D> payout;         // m against N
  };
  std::optional<Retractor> retractor;
};

// A uniform-pressure gas bag (sim/airbag, docs/airbag.md), SI.
struct AirbagSpec {
  std::string name;
  std::string shape = "sphere";                   // sphere | ellipsoid
  Eigen::Vector3d semi_axes{0, 0, 0};             // m, fully unfolded, along its frame's axes
  Eigen::Vector3d p_FO{0, 0, 0};                  // m, centre in its frame (S or W)
  std::string attached_to = "sled";               // sled | ground | belt:<belt name> (its lap line)
  bool enabled = true;                            // false: left out of the model (a run without it)
  std::vector<std::string> bodies;                // occupant.ellipsoid it can touch, expanded
  std::optional<double> deploy_time;              // s
  std::optional<double> deploy_acceleration;      // m/s², |sled acceleration| that fires it
  double deploy_delay = 0.0;                      // s, from the sensor firing to the inflator
  Table1D mass_flow;                              // kg/s against s since deployment
  Table1D temperature;                            // K against s since deployment (empty: ambient)
  double k = 1.4, gas_constant = 287.05;          // -, J/(kg·K)
  double ambient_pressure = 101325.0, ambient_temperature = 293.15;  // Pa, K
  struct Vent {
    std::string name;
    double area = 0.0;                            // m²
    double discharge = 0.6;
    double open_pressure = 0.0;                   // Pa gauge
  };
  std::vector<Vent> vents;
  double permeability = 0.0;                      // m/(s·Pa)
  double heat_transfer = 0.0;                     // W/(m²·K)
};

// A Wayne State airbag of the HSRI supplement (sim/airbag/wsu_bag.h, docs/airbag.md): Table 1's
// quantities, SI.
struct WsuAirbagSpec {
  std::string name;
  std::string variant = "driver";                 // driver (NFLAG 1) | passenger (NFLAG 2)
  Eigen::Vector3d center{0, 0, 0};                // m, X_A, Y_A, Z_A in S
  Eigen::Vector3d axis{1, 0, 0};                  // unit, from the occupant toward the bag, in S
  std::string torso;                              // occupant.ellipsoid whose centre is X_T
  std::vector<std::string> bodies;                // occupant.ellipsoid, expanded
  double gas_density = 0.0;                       // kg/m³, ρ0
  double initial_radius = 0.0;                    // m, R0
  double initial_pressure = 0.0;                  // Pa gauge, P0
  double membrane_thickness = 0.0, membrane_modulus = 0.0, rebound_modulus = 0.0;  // m, Pa, Pa: h, E, ECON
  std::string modulus_switch = "rebound";         // rebound | collapse
  double inflation_start = 0.0, inflation_end = 0.0;  // s, TBEG, TIEG
  double inflow = 0.0;                            // kg/s, C
  double k = 1.4;
  double torso_width = 0.0, torso_half_depth = 0.0;  // m, λ, C_T
  double length = 0.0;                            // m, L (passenger)
  double bottomed_stiffness = 0.0;                // N/m, k_B
  double max_collapse = 0.0;                      // m, CDMAX
  double vent_pressure = 0.0, vent_area = 0.0, discharge = 0.0;  // Pa, m², -: P_v, A, B
  double collapse_force = 0.0, force_tolerance = 0.0;  // N: FMAX, FOREPS
  double full_force_deflection = 0.0;             // m, δ_eff
  double atmosphere = 101325.0;                   // Pa
};

struct PulseSpec {
  double yaw = 0, pitch = 0, roll = 0;              // rad
  Eigen::Vector3d v0_S{0, 0, 0};                    // m/s
  Eigen::Vector3d attitude_rate0{0, 0, 0};          // ψ̇, θ̇, φ̇, rad/s
  std::map<std::string, Table1D> acceleration;      // "x".."yaw": m/s^2 or rad/s^2 against s
  std::optional<std::string> standard;              // generated pulse name
  std::optional<double> standard_peak, standard_delta_v;  // m/s^2, m/s
  bool standard_yaw_right = false;
};

struct SolverSpec {
  double t_end = 0.0;                // s
  std::string integrator = "dopri5";
  double dt = 1e-4, dt_min = 1e-7, dt_max = 5e-4;  // s
  double rtol = 1e-6, atol = 1e-8;
  int threads = 0;
};

struct OutputSpec {
  double print_interval = 0.005;     // s
  double channel_interval = 1e-4;    // s
  std::vector<ViewSpec> views;
  std::vector<double> strip_times;   // s
  bool frames = true, animation = true, report = true;
  double animation_time_scale = 1.0;  // s of animation.glb per s of crash
  double film_interval = 0.0;        // s between film frames; 0: the films use the print snapshots
};

struct TestDataSpec {
  std::filesystem::path file;
  std::string format;                // csv | iso-mme
  DecimalMark decimal = DecimalMark::automatic;  // a CSV's decimal mark
  std::vector<TestChannelMap> channels;
};

// A requirement the deck adds to its rule, or a paragraph whose limit it replaces
// (criteria.requirements). Exactly one of `paragraph` and `criterion` is given.
struct RequirementSpec {
  std::string rule;             // the rule of `paragraph` (a find_regulation name)
  std::string paragraph;        // a key or paragraph of `rule`; empty: a new requirement
  std::string criterion;        // a new requirement: the criterion_catalogue id it judges
  std::string id;               // a new requirement's key (default: the criterion)
  std::string title, source;    // empty: the paragraph's own
  std::optional<double> limit;  // SI, in the criterion's unit; empty: the paragraph's own, or none
  SourceLocation where;         // of its `paragraph` or `criterion` key, for what the model finds later
  std::string key_path;         // "criteria.requirements[0].criterion"
};

// A discrete nonlinear spring between two points (springs[i]; sim/solver/discrete_spring.h): a
// body point and another body point or a point of the sled.
struct SpringEndSpec {
  std::string body;                  // "sled" or "<occupant>.<segment>"
  Eigen::Vector3d point{0, 0, 0};    // m, in S (sled) or in the segment frame
};

struct SpringSpec {
  std::string name;
  SpringEndSpec ends[2];
  bool compression = false;          // false: pulls while longer than its free length; true: pushes while shorter
  Table1D loading;                   // N against the deformation (m)
  std::optional<Table1D> unloading;  // N against the deformation (m)
  double hysteresis_slope = 0.0;     // N/m; 0 with no unloading table: elastic
  double elastic_limit = 0.0;        // m
  double damping = 0.0;              // N*s/m, while deformed
  std::optional<double> free_length; // m; absent: the distance when the pulse starts (after seating)
};

struct DeckSpec {
  std::filesystem::path path;        // the deck file
  std::string hash;                  // SHA-256 over the deck and every included file
  std::vector<std::filesystem::path> files;  // every file read
  std::string title, description;
  UnitSystem units = UnitSystem::SI;
  double gravity = kStandardGravity;  // m/s^2
  std::vector<OccupantSpec> occupants;
  SeatSpec seat;
  std::vector<SurfaceSpec> surfaces;
  std::vector<ContactSpec> contacts;
  std::vector<BeltSpec> belts;
  std::vector<AirbagSpec> airbags;
  std::vector<SpringSpec> springs;
  std::optional<SeatInFrontSpec> seat_in_front;
  std::vector<WsuAirbagSpec> wsu_airbags;
  PulseSpec pulse;
  SolverSpec solver;
  OutputSpec output;
  std::string regulation = "far25.562";
  bool dual_upper_torso_straps = false;
  std::vector<RequirementSpec> requirements;
  std::vector<TestDataSpec> test_data;
  // Where each item of the deck was written ("occupants[0]", "seat", "contacts[2]"...), so that
  // what only the model can find is still reported at its place.
  std::map<std::string, SourceLocation> places;

  // The place of `key_path` (file only when unknown).
  SourceLocation place_of(const std::string& key_path) const;
};

}  // namespace sim
