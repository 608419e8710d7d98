// The seatsim deck format. Every key a deck may hold is listed here with its kind, unit,
// default and meaning; docs/deck.md and docs/deck.schema.json are generated from this file.
#include "sim/deck/schema.h"
#include "sim/deck/schema_builder.h"

#include "sim/criteria/criterion_catalogue.h"

#include <memory>

namespace sim::deck {
namespace {

using namespace schema_builder;
constexpr double kDegreeInRadians = 0.017453292519943295;

const std::vector<std::string> kRegions = {"head", "neck", "torso", "pelvis", "upper_arm", "forearm",
                                           "thigh", "lower_leg", "foot", "other"};

// ---------------------------------------------------------------------------------------------
// Force laws, shared by cushions, contacts and joints.

const Schema& friction_schema() {
  static const Schema s{"friction", "Coulomb friction opposite the tangential slip, reduced sinusoidally "
                        "below `slip_speed` (SOM-TA 2.4.1): F = μN·sin(π v / (2 v_lim)).",
      {
          number("coefficient", "Friction coefficient μ.").req().ge0(),
          qty("slip_speed", Q::Velocity, "Speed v_lim below which the force ramps down.").def("12 in/s").gt0(),
      }};
  return s;
}

const Schema& law_schema() {
  static const Schema s{"law", "A force-penetration law. `type` picks the law; each law reads only its own keys.",
      {
          enm("type", {"exponential", "tabulated", "foam", "linear"},
              "exponential: F = A(e^{bδ} − 1) + C·δ̇ with C = (C0/(A b))·A b e^{bδ} (SOM-TA eqs. 40-44); "
              "tabulated: loading/unloading tables (MADYMO); foam: TTI sphere-into-foam (Appendix A); "
              "linear: F = k δ + c δ̇.").req(),
          qty("A", Q::Force, "exponential: force coefficient A.").gt0(),
          qty("b", Q::InverseLength, "exponential: exponent coefficient b.").gt0(),
          qty("C0", Q::LinearDamping, "exponential: damping coefficient at zero deflection.").def("0").ge0(),
          qty("stiffness", Q::LinearStiffness, "linear: stiffness k.").gt0(),
          qty("damping", Q::LinearDamping, "linear and tabulated: damping c.").def("0").ge0(),
          table("loading", Q::Length, Q::Force, "tabulated: force against penetration while loading."),
          table("unloading", Q::Length, Q::Force, "tabulated: force against penetration while unloading "
                "(absent: unload along `hysteresis_slope`)."),
          qty("hysteresis_slope", Q::LinearStiffness, "tabulated: unloading slope when no unloading table is "
              "given (absent: unload along the loading curve, elastic)").gt0(),
          qty("crush_stress", Q::Stress, "foam: crush (plateau) stress σ_Y.").gt0(),
          qty("thickness", Q::Length, "foam: foam thickness.").gt0(),
          qty("backing_stiffness", Q::LinearStiffness, "foam: series stiffness of the backing (absent: rigid).").gt0(),
          qty("radius", Q::Length, "foam: radius of the indenting sphere (absent: the ellipsoid's mean radius).").gt0(),
          number("yield_strain", "foam: strain ε₁ where the crush plateau starts (TTI 0.03).").def("0.03").gt0(),
          number("densification_strain", "foam: strain ε₂ where densification starts (TTI 0.76).").def("0.76").gt0(),
          qty("densification_modulus", Q::Stress, "foam: modulus E₃ beyond ε₂ (TTI 3174 psi).").def("0").ge0(),
          qty("unloading_slope", Q::LinearStiffness, "foam: unloading slope (absent: elastic unloading).").gt0(),
      }};
  return s;
}

// ---------------------------------------------------------------------------------------------
// Occupants.

// Provenance keys every block of an occupant file may carry (docs/occupant-format.md).
std::vector<Field> provenance() {
  return {str("source", "Where the data of this block come from."),
          boolean("assumed", "Some value here is an engineering estimate (see note)."),
          str("note", "Why, and how a value was obtained.")};
}

Schema with_provenance(Schema s) {
  for (Field& f : provenance()) s.fields.push_back(f);
  return s;
}

F rotation(std::string key, std::string doc) { return make(key, Kind::Rotation, doc); }
F any(std::string key, std::string doc) { return make(key, Kind::Any, doc); }

const Schema& function_schema() {
  static const Schema s = with_provenance({"function", "A named table y(x) (docs/occupant-format.md).",
      {
          any("x", "Abscissae (in x_unit)."),
          any("y", "Ordinates (in y_unit)."),
          str("x_unit", "Unit of x."),
          str("y_unit", "Unit of y."),
          enm("outside", {"hold", "linear", "zero"}, "Values outside the table.").def("linear"),
      }});
  return s;
}

const Schema& dof_resistance_schema() {
  static const Schema s = with_provenance({"dof_resistance", "Resistance of one degree of freedom (MADYMO).",
      {
          enm("dof", {"phi", "theta", "psi"}, "Cardan angle: φ about x, θ about y′, ψ about z″.").req(),
          str("loading", "Function name: torque against angle while loading.").req(),
          str("unloading", "Function name: torque against angle while unloading (absent: elastic)."),
          qty("damping", Q::RotationalDamping, "Viscous damping.").def("0").ge0(),
          qty("friction", Q::Moment, "Coulomb friction torque (a stick spring with a sliding anchor: holds below it, slides at it).").def("0").ge0(),
      }});
  return s;
}

const Schema& hold_schema() {
  static const Schema s{"hold", "Hold torque sized to support the distal chain (SAE J963, SOM-TA 2.3).",
      {number("g", "Load in g the joint just holds in the reference posture (1; 2 for the torso joints).").req().gt0()}};
  return s;
}

const Schema& resistance_schema() {
  static const Schema s = with_provenance({"resistance", "Joint resistance (SOM-TA 2.3, MADYMO 4).",
      {
          enm("model", {"none", "linear", "tabulated", "flexion_torsion", "somta_dummy", "somta_human", "locked"},
              "none: free; linear: spring-damper with Coulomb friction; tabulated: MADYMO torque tables per "
              "degree of freedom; flexion_torsion: MADYMO bending and torsion tables; somta_dummy: constant "
              "friction torque M_D, a cubic rise to the limit and viscous J (figure 9); somta_human: viscous J, "
              "limit moment and muscle tone (figure 10); locked: no relative motion.").def("none"),
          qty("stiffness", Q::RotationalStiffness, "linear: stiffness.").ge0(),
          qty("damping", Q::RotationalDamping, "Viscous damping J.").def("0").ge0(),
          qty("friction", Q::Moment, "Coulomb friction torque (a stick spring with a sliding anchor: holds below it, slides at it).").def("0").ge0(),
          list("dofs", dof_resistance_schema(), "tabulated: one entry per degree of freedom."),
          str("flexion", "flexion_torsion: function name of the bending torque."),
          str("torsion", "flexion_torsion: function name of the torsion torque."),
          qty("friction_torque", Q::Moment, "somta_dummy: constant friction torque M_D.").ge0(),
          map("hold", hold_schema(), "somta_dummy: size M_D to hold this many g."),
          qty("cubic_start", Q::Angle, "somta_dummy/somta_human: angle where the cubic rise begins.").ge0(),
          qty("limit_torque", Q::Moment, "Torque reached at the joint's limit angle.").ge0(),
          qty("limit_stiffness", Q::RotationalStiffness, "Stiffness beyond the limit angle.").ge0(),
          qty("muscle_tone", Q::Moment, "somta_human: muscle-tone moment M'.").ge0(),
          qty("release_angle", Q::Angle, "somta_human: displacement after which M' vanishes.").gt0(),
      }});
  return s;
}

const Schema& beam_law_schema(const char* name, Q a, Q b, Q c) {
  // Two static schemas (axial, bending) with their own units.
  static std::vector<std::unique_ptr<Schema>> made;
  made.push_back(std::make_unique<Schema>(with_provenance({name, "Exponential stiffness F = A(e^{bδ} − 1) "
      "(SOM-TA eq. 40) with damping C0 at zero deflection.",
      {
          enm("model", {"exponential"}, "Law.").def("exponential"),
          qty("A", a, "Coefficient A.").req().gt0(),
          qty("b", b, "Exponent coefficient b.").req().gt0(),
          qty("C0", c, "Damping at zero deflection.").def("0").ge0(),
      }})));
  return *made.back();
}

const Schema& arc_beam_schema() {
  static const Schema& axial = beam_law_schema("beam_axial", Q::Force, Q::InverseLength, Q::LinearDamping);
  static const Schema& bending = beam_law_schema("beam_bending", Q::Moment, Q::InverseAngle, Q::RotationalDamping);
  static const Schema s = with_provenance({"arc_beam", "2-D deformable spine or neck (SOM-TA 2.2): a circular arc "
      "of variable length between two segments.",
      {
          qty("arc_length", Q::Length, "Initial arc length (S or ρ3).").req().gt0(),
          qty("offset_parent", Q::Length, "Arc end behind the parent's mass centre (e1, e2).").def("0"),
          qty("offset_child", Q::Length, "Arc end behind the child's mass centre (e2, e3).").def("0"),
          map("axial", axial, "Axial stiffness.").req(),
          map("bending", bending, "Bending stiffness.").req(),
      }});
  return s;
}

const Schema& joint_schema() {
  static const Schema s = with_provenance({"joint", "The joint of a segment to its parent.",
      {
          str("name", "Joint name (e.g. lumbar, neck_lower, knee_right).").req().ident(),
          integer("number", "The source's joint number."),
          enm("type", {"ball", "hinge", "cardan", "flexion_torsion", "fixed", "arc_beam", "free"},
              "ball: 3 rotations (quaternion, no singularity); hinge: 1 rotation about axis; cardan: φ x, θ y′, "
              "ψ z″ (MADYMO); flexion_torsion: bending and twist (MADYMO); fixed; arc_beam: SOM-TA 2-D spine/neck.").req(),
          vec3("in_parent", Q::Length, "Joint centre in the parent segment frame.").req(),
          vec3("in_child", Q::Length, "Joint centre in this segment's frame.").def("[0, 0, 0]"),
          rotation("frame_in_parent", "Joint coordinate system on the parent (MADYMO)."),
          rotation("frame_in_child", "Joint coordinate system on the child."),
          vec3("axis", Q::Dimensionless, "hinge: unit axis in the joint frames (the child turns +angle about it).").def("[0, 1, 0]"),
          str("coordinate", "The source's name of the joint coordinate (e.g. alpha5)."),
          qty("reference_angle", Q::Angle, "hinge: the source coordinate's value in the reference posture "
              "(SOM-TA α = 90°).").def("0 deg"),
          qty("limit_angle", Q::Angle, "SOM-TA β (Table 6): the flexion limit.").gt0(),
          map("resistance", resistance_schema(), "Joint resistance."),
          map("beam", arc_beam_schema(), "arc_beam: the beam."),
      }});
  return s;
}

const Schema& ellipsoid_schema() {
  static const Schema s = with_provenance({"ellipsoid", "A contact surface fixed to a segment (also drawn in frames).",
      {
          str("name", "Name, unique in the occupant (e.g. head, knee_right).").req().ident(),
          enm("shape", {"ellipsoid", "sphere", "cylinder"}, "Shape (SOM-TA uses all three).").def("ellipsoid"),
          vec3("center", Q::Length, "Centre in the segment frame.").def("[0, 0, 0]"),
          vec3("semi_axes", Q::Length, "ellipsoid: semi-axes a, b, c along its x, y, z."),
          qty("radius", Q::Length, "sphere, cylinder: radius.").gt0(),
          qty("half_length", Q::Length, "cylinder: half length along its z.").gt0(),
          rotation("orientation", "Axes in the segment frame."),
          number("degree", "MADYMO hyper-ellipsoid degree.").def("2").gt0(),
          str("stiffness", "Function name: force against penetration (MADYMO ellipsoid characteristic)."),
          enm("region", kRegions, "Body region for colours and reports (absent: from the segment's name)."),
      }});
  return s;
}

const Schema& accelerometer_schema() {
  static const Schema s = with_provenance({"accelerometer", "A virtual accelerometer at a point of a segment.",
      {
          str("name", "Name (head, chest, pelvis...).").req().ident(),
          str("segment", "Segment it is fixed to.").req(),
          vec3("point", Q::Length, "Position in the segment frame.").def("[0, 0, 0]"),
      }});
  return s;
}

const Schema& load_cell_schema() {
  static const Schema s = with_provenance({"load_cell", "A load cell across a joint: the force and moment the "
      "mount segment exerts on the other side, about the joint centre, in cell axes whose z points from the "
      "joint into the mount segment (so Fz is positive in tension, SAE J211).",
      {
          str("name", "Channel name: lumbar, neck, femur_left, femur_right ...").req().ident(),
          str("joint", "The joint it measures.").req(),
          enm("mount", {"child", "parent"}, "The segment the cell sits in.").def("child"),
          vec3("axis", Q::Dimensionless, "Cell z in the mount segment frame (absent: toward its mass centre)."),
      }});
  return s;
}

const Schema& shoulder_zone_schema() {
  static const Schema s = with_provenance({"shoulder_zone", "Where an upper torso strap must cross the left "
      "shoulder (14 CFR 25.562(c)(3)): between the side of the neck and the shoulder tip, where it passes the "
      "segment's coronal plane (x) through them; the right shoulder is its mirror in y.",
      {
          str("segment", "The segment the landmarks are fixed to (the upper torso).").req(),
          vec3("neck", Q::Length, "The side of the neck on the shoulder line, left side, segment frame.").req(),
          vec3("tip", Q::Length, "The left shoulder tip (acromion), segment frame.").req(),
          vec3("fit", Q::Length, "Where the belt is worn at the start (its position on the zone, projected on the "
               "landmark line); absent: midway between the landmarks."),
      }});
  return s;
}

const Schema& pelvis_zone_schema() {
  static const Schema s = with_provenance({"pelvis_zone", "Where a lap belt must cross the body's midline "
      "(14 CFR 25.562(c)(4)): above the thighs and below the iliac crests, where it passes the segment's "
      "mid-sagittal plane (y) through them.",
      {
          str("segment", "The segment the landmarks are fixed to (the pelvis).").req(),
          vec3("thigh", Q::Length, "The top of the thighs at the front of the pelvis, on the midline, segment frame.").req(),
          vec3("iliac_crest", Q::Length, "The height of the iliac crests (anterior superior iliac spines) at the "
               "front of the pelvis, on the midline, segment frame.").req(),
          vec3("fit", Q::Length, "Where the belt is worn at the start (its position on the zone, projected on the "
               "landmark line); absent: midway between the landmarks."),
      }});
  return s;
}

const Schema& belt_zones_schema() {
  static const Schema s{"belt_zones", "The body zones the belts must stay on; absent: their position is not assessed.",
      {
          map("shoulder", shoulder_zone_schema(), "The upper torso strap's zone."),
          map("pelvis", pelvis_zone_schema(), "The lap belt's zone."),
      }};
  return s;
}

const Schema& segment_schema() {
  static const Schema s = with_provenance({"segment", "One rigid segment of an occupant.",
      {
          str("name", "Name, unique in the occupant.").req().ident(),
          integer("number", "The source's segment number."),
          str("parent", "Parent segment; ~ for the root (free 6-DOF joint).").req(),
          qty("mass", Q::Mass, "Mass (give mass or weight).").gt0(),
          qty("weight", Q::Force, "Weight at the file's 1 g (give mass or weight).").gt0(),
          vec3("com", Q::Length, "Mass centre in the segment frame.").def("[0, 0, 0]"),
          vec3("inertia", Q::Inertia, "Principal moments about the mass centre, in the inertia frame.").req(),
          vec3("inertia_products", Q::Inertia, "Products Ixy, Ixz, Iyz (non-principal input).").def("[0, 0, 0]"),
          rotation("inertia_frame", "Orientation of the inertia axes in the segment frame."),
          qty("length", Q::Length, "Joint-to-joint length (SOM-TA L_n), for checks and graphics.").gt0(),
          map("joint", joint_schema(), "The joint to the parent (required unless root)."),
          list("ellipsoids", ellipsoid_schema(), "Contact surfaces."),
      }});
  return s;
}

const Schema& posture_definition_schema() {
  static const Schema s = with_provenance({"posture_definition", "A posture stored with an occupant.",
      {
          str("description", "What posture this is."),
          enm("mode", {"joint", "absolute"}, "joint: joint angles; absolute: each segment's orientation in S.").def("joint"),
          vec3("root_position", Q::Length, "Root origin in S.").def("[0, 0, 0]"),
          dict_of("segments", Kind::Rotation, Q::Angle, "absolute: orientation of each segment in S."),
          dict_of("joints", Kind::Any, Q::Angle, "joint: angle of each joint (an angle for a hinge, "
                  "[φ, θ, ψ] for 3-DOF joints)."),
      }});
  return s;
}

const Schema& occupant_definition_schema() {
  static const Schema s = with_provenance({"occupant_definition", "A full occupant model: the format of "
      "data/occupants/*.yaml (docs/occupant-format.md).",
      {
          str("name", "Model name.").req(),
          str("description", "What this occupant is."),
          enm("units", {"SI", "english"}, "Units of this definition (overrides the deck's).").def("SI"),
          enm("kind", {"dummy", "human"}, "Dummy or human (informational; joint resistance decides).").def("dummy"),
          enm("planar", {"xz"}, "xz: motion restricted to the x-z plane (SOM-TA 2-D model)."),
          enm("frames", {"com", "joint", "mixed"}, "Where the segment frames sit (informational).").def("mixed"),
          qty("total_mass", Q::Mass, "The source's stated total, checked against the segments' sum (1 %).").gt0(),
          qty("total_weight", Q::Force, "The stated total as a weight at the file's 1 g (checked likewise).").gt0(),
          list("segments", segment_schema(), "Segments, parents before children.").req(),
          list("accelerometers", accelerometer_schema(), "Virtual accelerometers."),
          list("load_cells", load_cell_schema(), "Load cells across joints."),
          map("belt_zones", belt_zones_schema(), "Where the belts must stay on the body."),
          map("reference_posture", posture_definition_schema(), "The posture the data are given in."),
          map("initial_posture", posture_definition_schema(), "A posture a source's simulation starts from."),
          dict("functions", function_schema(), "Named tables referenced by resistances and ellipsoids."),
          list_of("corrections", Kind::String, Q::Dimensionless, "Changes made to the source's printed data."),
          any("notes", "Remarks (free form)."),
          any("lateral_spacing", "Documented half-spacings LS, LH (informational)."),
          any("e3", "Documented head offset e3 (informational)."),
          any("mass_distribution_note", "How the segment masses were obtained (informational)."),
          any("measured_weights", "Measured weights of segment groups (informational)."),
          any("rho_derivation", "How the CG distances were obtained (informational)."),
      }});
  return s;
}

const Schema& posture_schema() {
  static const Schema s{"posture", "Initial position of an occupant in the sled frame S.",
      {
          vec3("pelvis", Q::Length, "Position of the root segment's origin in S.").req(),
          vec3("orientation", Q::Angle, "Yaw, pitch, roll of the root segment in S.").def("[0, 0, 0]"),
          dict_of("joints", Kind::Any, Q::Angle, "Joint angles by joint name, relative to the stored posture: an "
                  "angle for a hinge, [φ, θ, ψ] (intrinsic x-y′-z″) for 3-DOF joints."),
          vec3("velocity", Q::Velocity, "Initial velocity of the root segment's origin relative to the sled, in S "
               "(the sled's own motion, its rotation included, is added).").def("[0, 0, 0]"),
          vec3("angular_velocity", Q::AngularVelocity, "Initial angular velocity of the root segment relative to "
               "the sled, in S (the sled's attitude rate is added).").def("[0, 0, 0]"),
          dict_of("joint_rates", Kind::Any, Q::AngularVelocity, "Initial joint rates by joint name: a rate for a "
                  "hinge or an arc beam's bending; for 3-DOF joints [ωx, ωy, ωz], the child segment's angular "
                  "velocity relative to its parent in the child's segment axes. Given at t = 0 after any seating."),
      }};
  return s;
}

const Schema& seating_schema() {
  static const Schema s{"seating", "How the occupant is brought to equilibrium before the pulse (SOM-TA 4.2).",
      {
          enm("method", {"none", "settle"}, "none: start where placed; settle: run under 1 g with extra "
              "damping until the residual is small.").def("settle"),
          qty("duration", Q::Time, "Longest settling run.").def("1 s").gt0(),
          qty("residual_speed", Q::Velocity, "Settled when every segment is slower than this.").def("0.002 m/s").gt0(),
      }};
  return s;
}

const Schema& output_point_schema() {
  static const Schema s{"output_point", "A point of a segment whose position, velocity and acceleration are written "
                        "as channels <occupant>.<name>.position|velocity|accel.x|y|z (docs/solver.md).",
      {
          str("name", "Channel name (knee_left, chin...): not one of the occupant's accelerometers or load cells.")
              .req().ident(),
          str("segment", "Segment the point is fixed to.").req(),
          vec3("point", Q::Length, "Position in the segment frame.").def("[0, 0, 0]"),
          enm("frame", {"sled", "world"}, "sled: the motion relative to the sled frame S, in S axes (what a film "
              "analysis measures); world: the motion in the inertial frame W, in W axes.").def("sled"),
          list_of("quantities", Kind::String, Q::Dimensionless, "Which of position, velocity, acceleration to write "
                  "(default: all three)."),
          enm("cfc", {"60", "180", "600", "1000", "none"}, "SAE J211 channel frequency class the channels are "
              "filtered at after the run (none: as solved).").def("none"),
      }};
  return s;
}

const Schema& occupant_schema() {
  static const Schema s{"occupant", "One occupant in the deck.",
      {
          str("name", "Occupant name used in channel names (e.g. left, center, right).").req().ident(),
          name_or_map("model", occupant_definition_schema(), "A standard occupant (hybrid3-50th, "
                      "somta-part572-50th-3d, somta-human-50th-3d, tti-95th-male, tti-5th-female, tti-6yr-child), "
                      "a path to an occupant file, or an inline definition.").req(),
          integer("place", "Seat place 1..3 (left to right) on a multi-place seat.").def("1").range(1, 3),
          integer("seat_pan_node", "fe seat: the node of the seat-pan accelerometer under this occupant; its "
                  "acceleration in S is <occupant>.seat_pan.accel.x|y|z, the DRI input (absent: no seat-pan channel; "
                  "a rigid seat's pan is the sled).").range(1, 1e9),
          enm("posture", {"reference", "initial"}, "Which stored posture to start from, before the position's "
              "joint angles are applied (absent: initial if the file has one, else reference)."),
          map("position", posture_schema(), "Initial position.").req(),
          map("seating", seating_schema(), "Initial seating procedure."),
          list("output_points", output_point_schema(), "Body points whose motion is written as channels."),
      }};
  return s;
}

// ---------------------------------------------------------------------------------------------
// Seat.

const Schema& allowables_schema() {
  static const Schema s{"allowables", "Design allowables of a material (MMPDS Fty, Ftu, e), distinct from the "
                        "stress-strain curve the solver uses; each is optional, and a check that needs a "
                        "missing one is not assessed.",
      {
          qty("yield", Q::Stress, "Tensile yield strength Fty (0.2 % offset).").gt0(),
          qty("ultimate", Q::Stress, "Tensile ultimate strength Ftu.").gt0(),
          number("elongation", "Elongation at break e, as a strain (0.10 for 10 %).").range(1e-6, 1.0),
          str("basis", "Where the values come from: \"MMPDS-17 A-basis\", \"ASSUMED\"..."),
      }};
  return s;
}

const Schema& material_schema() {
  static const Schema s{"material", "Trilinear elastic-plastic material (SOM-TA 3.4).",
      {
          str("name", "Material name.").req(),
          qty("E", Q::Stress, "Young's modulus.").req().gt0(),
          qty("G", Q::Stress, "Shear modulus (absent: E / (2(1 + ν)) with ν = 0.3).").gt0(),
          qty("yield1", Q::Stress, "First yield stress σy1 (absent: elastic).").gt0(),
          qty("tangent1", Q::Stress, "Tangent modulus E*1 after σy1.").ge0(),
          qty("yield2", Q::Stress, "Second yield stress σy2.").gt0(),
          qty("tangent2", Q::Stress, "Tangent modulus E*2 after σy2.").ge0(),
          qty("density", Q::Density, "Density (for a dynamic seat).").def("2700 kg/m^3").gt0(),
          map("allowables", allowables_schema(), "Design allowables for the margins of safety (absent: the "
              "strength checks of this material's elements are not assessed)."),
          enm("rupture", {"none", "elongation", "ultimate"}, "Rupture law of its beams: an element opens (carries "
              "nothing from then on) when a section point reaches the allowable elongation (strain) or ultimate "
              "strength (stress). none: the elements never break, whatever they carry.").def("none"),
      }};
  return s;
}

const Schema& section_schema() {
  static const Schema s{"section", "Beam cross-section.",
      {
          str("name", "Section name.").req(),
          enm("shape", {"tube", "rect_tube", "round", "rect", "general"}, "Shape.").req(),
          qty("diameter", Q::Length, "tube, round: outer diameter.").gt0(),
          qty("thickness", Q::Length, "tube, rect_tube: wall thickness.").gt0(),
          qty("width", Q::Length, "rect, rect_tube: width (along element y).").gt0(),
          qty("depth", Q::Length, "rect, rect_tube: depth (along element z).").gt0(),
          qty("area", Q::Area, "general: area.").gt0(),
          qty("Iy", Q::SecondMomentOfArea, "general: second moment about y.").gt0(),
          qty("Iz", Q::SecondMomentOfArea, "general: second moment about z.").gt0(),
          qty("J", Q::SecondMomentOfArea, "general: torsion constant.").gt0(),
          qty("cy", Q::Length, "general: extreme fibre distance along y.").gt0(),
          qty("cz", Q::Length, "general: extreme fibre distance along z.").gt0(),
          boolean("local_buckling", "Thin-walled tube local buckling (SOM-TA 3.5).").def("false"),
      }};
  return s;
}

const Schema& node_schema() {
  static const Schema s{"node", "Seat node.",
      {
          integer("id", "Node number.").req().range(1, 1e9),
          vec3("position", Q::Length, "Position in the sled frame S.").req(),
          qty("mass", Q::Mass, "Lumped mass at the node.").def("0").ge0(),
          boolean("record", "Record the node's displacement as channels seat.node.n<id>.displacement.x|y|z "
               "(m, in S).").def("false"),
      }};
  return s;
}

const Schema& fitting_schema() {
  static const Schema s{"fitting", "A fitting at an element end (a joint, pin or bolted lug): its margin is checked "
                        "against the end force, and it may break.",
      {
          qty("allowable_load", Q::Force, "Allowable load (magnitude of the element's end force).").req().gt0(),
          number("fitting_factor", "Factor on the load before it is compared with allowable_load (1.15, "
                 "14 CFR 25.625).").def("1").range(1.0, 10.0),
          boolean("breaks", "Reaching the allowable opens the element at this end (rupture).").def("false"),
      }};
  return s;
}

const Schema& element_schema() {
  static const Schema s{"element", "Two-node 3-D beam element (SOM-TA 3.2).",
      {
          integer("id", "Element number.").req().range(1, 1e9),
          list_of("nodes", Kind::Integer, Q::Dimensionless, "Node numbers i and j.").req(),
          str("section", "Section name.").req(),
          str("material", "Material name.").req(),
          integer("reference_node", "Node fixing the element y axis (figure 19).").req(),
          str("release_i", "Six release codes at end i, 1 = released (u v w θx θy θz), e.g. \"000011\".").def("000000"),
          str("release_j", "Six release codes at end j.").def("000000"),
          boolean("elastic", "The element stays elastic, without yield or local buckling, whatever its "
                  "material and section say (SOM-TA's element flag 1).").def("false"),
          map("fitting_i", fitting_schema(), "Fitting at end i."),
          map("fitting_j", fitting_schema(), "Fitting at end j."),
      }};
  return s;
}

const Schema& support_schema() {
  static const Schema s{"support", "A support (seat leg attachment to the floor track).",
      {
          integer("node", "Node number.").req(),
          str("fixed", "Six codes, 1 = held (u v w θx θy θz).").def("111111"),
          vec3("displacement", Q::Length, "Prescribed displacement before the pulse (floor warping).").def("[0, 0, 0]"),
          vec3("rotation", Q::Angle, "Prescribed rotation before the pulse (floor warping).").def("[0, 0, 0]"),
          qty("warp_duration", Q::Time, "Time over which the warping is applied, before t = 0.").def("0.1 s").gt0(),
          qty("allowable_load", Q::Force, "Allowable load of the fitting (magnitude of the load vector on it); "
              "absent: the attachment check of this support is not assessed.").gt0(),
          number("fitting_factor", "Factor on the load before it is compared with allowable_load: 1.15 "
                 "(14 CFR 25.625), 1.33 for seat attachments (25.785(f)(3)).").def("1").range(1.0, 10.0),
      }};
  return s;
}

const Schema& seat_load_schema() {
  static const Schema s{"seat_load", "A load applied at a node against the run's time (seat-only analyses: a static "
                        "test load brought in through a body block at the belt anchors and the pan).",
      {
          integer("node", "Node number.").req(),
          enm("direction", {"x", "y", "z"}, "Seat axis of the force, or of the moment's vector.").req(),
          table("force", Q::Time, Q::Force, "Force against time (give force or moment)."),
          table("moment", Q::Time, Q::Moment, "Moment against time (give force or moment)."),
      }};
  return s;
}

const Schema& static_load_schema() {
  static const Schema s{"static_load", "A reference load of a static analysis (its value at load factor 1).",
      {
          integer("node", "Node number.").req(),
          enm("direction", {"x", "y", "z"}, "Seat axis of the force, or of the moment's vector.").req(),
          qty("force", Q::Force, "Force (give force or moment)."),
          qty("moment", Q::Moment, "Moment (give force or moment)."),
      }};
  return s;
}

const Schema& static_collapse_schema() {
  static const Schema s{"static_collapse", "Seat-only static analysis to collapse: the loads scaled by a load "
                        "factor found while one node is pushed along an axis (displacement control, past the "
                        "limit point); reports the limit load (14 CFR 25.561 body-block loads). The path is recorded against "
                        "a pseudo-time from 0 to solver.t_end, one sample per increment.",
      {
          list("loads", static_load_schema(), "Reference loads (at load factor 1).").req(),
          integer("node", "The driven node.").req(),
          enm("direction", {"x", "y", "z"}, "Seat axis along which the node is driven.").req(),
          qty("to", Q::Length, "Displacement of the driven node along the axis (signed) at the end of the path, or of its first leg.").req(),
          list_of("then_to", Kind::Quantity, Q::Length, "Further displacements of the driven node, each reached in "
                  "`steps` increments from the last: back towards 0 unloads (springback), on again reloads."),
          integer("steps", "Equal displacement increments (per leg).").def("50").range(1, 100000),
      }};
  return s;
}

const Schema& permanent_set_point_schema() {
  static const Schema s{"permanent_set_point", "A node whose permanent displacement is judged.",
      {
          str("name", "What it is: \"seat-pan reference point\", \"seat-back top\".").req(),
          integer("node", "Node number.").req(),
          enm("direction", {"x", "y", "z", "magnitude"}, "Seat axis of the judged component, or the "
              "magnitude of the displacement.").def("magnitude"),
          qty("limit", Q::Length, "Largest permanent displacement allowed (absent: reported only).").gt0(),
      }};
  return s;
}

const Schema& permanent_set_schema() {
  static const Schema s{"permanent_set", "After the run the seat is unloaded to rest (springback: every load "
                        "brought to zero in steps, the supports held where they are) and the permanent "
                        "displacement of these nodes from their place at t = 0 is judged (14 CFR 25.562(c)(8): "
                        "the seat must not deform so that it impedes evacuation; limits from AC 25.562-1B).",
      {
          list("points", permanent_set_point_schema(), "The judged nodes.").req(),
          integer("unload_steps", "Equal load decrements of the unloading.").def("10").range(1, 1000),
      }};
  return s;
}

const Schema& absorber_schema() {
  static const Schema s{"absorber", "Energy absorber between two nodes: strokes at a set load.",
      {
          integer("element", "Element whose axial behaviour it replaces.").req(),
          enm("type", {"constant", "tabulated"}, "constant: rigid-plastic at `load`; tabulated: load-stroke table.").def("constant"),
          qty("load", Q::Force, "Stroking load.").gt0(),
          table("curve", Q::Length, Q::Force, "Load against stroke (tabulated)."),
          qty("stiffness", Q::LinearStiffness, "Elastic stiffness before stroking.").gt0(),
          qty("max_stroke", Q::Length, "Stroke at which it bottoms out.").gt0(),
          number("stroke_hardening", "Slope while stroking as a fraction of the elastic stiffness (a massless "
                 "quasi-static seat needs a small one once every absorber strokes). Constant absorbers only: a "
                 "tabulated one takes the slope from its curve.").def("0.01").ge0(),
      }};
  return s;
}

const Schema& rigid_place_schema() {
  static const Schema s{"rigid_place", "Seat pan and back of one place of a rigid seat (SOM-TA rigid option).",
      {
          integer("place", "Place number 1..3.").def("1").range(1, 3),
          qty("pan_height", Q::Length, "Height Z_S of the seat pan reference line in S.").req(),
          qty("pan_angle", Q::Angle, "Pan angle θ_S to the sled x-y plane (nose up positive).").def("0 deg"),
          qty("back_x", Q::Length, "x of the seat back line at pan height.").req(),
          qty("back_angle", Q::Angle, "Back angle θ_B from the vertical (reclined positive).").def("0 deg"),
          qty("width", Q::Length, "Width of the place.").def("0.45 m").gt0(),
          qty("center_y", Q::Length, "y of the place centre line.").def("0 m"),
          qty("pan_depth", Q::Length, "Length of the pan forward of the back.").def("0.5 m").gt0(),
          qty("back_height", Q::Length, "Height of the back.").def("0.8 m").gt0(),
      }};
  return s;
}

const Schema& seat_schema() {
  static const Schema s{"seat", "The seat: rigid planes or a finite-element beam structure (SOM-TA 3).",
      {
          enm("type", {"rigid", "fe"}, "rigid: pan and back as planes; fe: beam model.").req(),
          str("name", "Seat description for the report."),
          list("places", rigid_place_schema(), "rigid: the places."),
          list("materials", material_schema(), "fe: materials."),
          list("sections", section_schema(), "fe: cross-sections."),
          list("nodes", node_schema(), "fe: nodes."),
          list("elements", element_schema(), "fe: beam elements."),
          list("supports", support_schema(), "fe: supports."),
          list("absorbers", absorber_schema(), "fe: energy absorbers."),
          list("loads", seat_load_schema(), "fe: nodal loads against time."),
          enm("coupling", {"quasi_static", "dynamic"}, "fe: quasi-static solve each step (SOM-TA) or "
              "explicit dynamics with lumped masses (element densities and node masses), substepped "
              "within each occupant step.").def("quasi_static"),
          number("mass_damping", "fe, dynamic: mass-proportional damping c (1/s), a force −c·m·v on "
                 "every node; 2ζω₁ damps the fundamental at ζ.").def("0").ge0(),
          map("static_collapse", static_collapse_schema(), "fe: a static analysis to collapse instead of the "
              "time history (no occupants)."),
          map("permanent_set", permanent_set_schema(), "fe: springback after the run and the permanent "
              "displacement of named nodes against limits."),
          enm("solve_start", {"extrapolated", "last"}, "fe, quasi_static: where each step's seat solve "
              "starts: the last solve's rate extrapolated to the new time (fewer Newton iterations), or "
              "the last solution (SOM-TA). The equilibrium reached is the same to the solver's tolerance.")
              .def("extrapolated"),
      }};
  return s;
}

// ---------------------------------------------------------------------------------------------
// Surfaces, contacts, belts.

const Schema& surface_schema() {
  static const Schema s{"surface", "A flat rectangle or a triangle mesh the occupant can touch.",
      {
          str("name", "Surface name.").req().ident(),
          enm("kind", {"cushion", "floor", "footrest", "headrest", "seat_in_front", "plane"}, "What it is.").def("plane"),
          list_of("corners", Kind::Vec3, Q::Length, "Three consecutive corners P1, P2, P3 of a rectangle "
                  "(the fourth is P1 + P3 − P2), in S; the normal (P2 − P1) × (P3 − P2) points toward the occupant."),
          str("mesh", "A triangle mesh file (OBJ, STL, glTF) instead of corners, relative to the deck."),
          qty("mesh_scale", Q::Dimensionless, "Scale applied to the mesh coordinates.").def("1").gt0(),
          vec3("mesh_offset", Q::Length, "Translation of the mesh in S.").def("[0, 0, 0]"),
          qty("thickness", Q::Length, "Zero-load cushion thickness t0 (the surface is the rigid base).").def("0").ge0(),
          qty("overhang", Q::Length, "How far the contact face reaches beyond the corners or seat nodes on every "
              "side (a cushion overhanging its frame; MADYMO's FIN).").def("0").ge0(),
          str("attached_to", "sled (moves with the pulse) or ground.").def("sled"),
          list_of("seat_nodes", Kind::Integer, Q::Dimensionless, "Four FE seat nodes carrying the surface: its "
                  "corners P1..P4 are these nodes (they move with the deformed seat), and the surface's contact "
                  "loads go to them (SOM-TA two-way coupling). Replaces corners."),
      }};
  return s;
}

const Schema& contact_schema() {
  static const Schema s{"contact", "A contact pair: occupant ellipsoids against a surface or another ellipsoid.",
      {
          str("name", "Name used in channels (default body/surface).").ident(),
          list_of("bodies", Kind::String, Q::Dimensionless, "Ellipsoids as occupant.ellipsoid; "
                  "occupant.* for all of an occupant's.").req(),
          str("surface", "Surface name (or give `other`)."),
          list_of("other", Kind::String, Q::Dimensionless, "Ellipsoids on the other side (ellipsoid-ellipsoid)."),
          map("law", law_schema(), "Force-penetration law.").req(),
          map("friction", friction_schema(), "Friction."),
          boolean("predict_impact", "Record time and relative velocity of first contact.").def("false"),
      }};
  return s;
}

const Schema& anchor_schema() {
  static const Schema s{"anchor", "A belt anchor.",
      {
          vec3("position", Q::Length, "Position in S.").req(),
          str("attached_to", "sled, ground or node:<id>.").def("sled"),
          qty("allowable_load", Q::Force, "Allowable load of the anchor fitting (magnitude of the webbing's pull "
              "on it); absent: this anchor's check is not assessed.").gt0(),
          number("fitting_factor", "Factor on the load before it is compared with allowable_load (1.33 for "
                 "seat and belt attachments, 14 CFR 25.785(f)(3)).").def("1").range(1.0, 10.0),
      }};
  return s;
}

const Schema& webbing_schema() {
  static const Schema s{"webbing", "Webbing force-strain law: piecewise linear (3 segments in SOM-TA).",
      {
          table("loading", Q::Dimensionless, Q::Force, "Force against strain while loading.").req(),
          qty("unloading_slope", Q::Force, "Slope dF/dε of unloading (absent: 5× the first loading slope).").gt0(),
          qty("slack", Q::Length, "Slack taken up before the belt carries load.").def("0").ge0(),
          number("chest_friction", "Fraction of the free-length load lost over the chest (SOM-TA).").def("0").range(0, 1),
      }};
  return s;
}

const Schema& retractor_schema() {
  static const Schema s{"retractor", "Retractor on the free end of a belt (MADYMO 7).",
      {
          str("at", "Anchor name it sits at.").req(),
          qty("lock_time", Q::Time, "Locks at this time (absent: by acceleration).").ge0(),
          qty("lock_acceleration", Q::Acceleration, "Locks when the sled acceleration exceeds this.").def("0.7 g").gt0(),
          table("payout", Q::Force, Q::Length, "Film-spool pay-out against belt force after locking."),
      }};
  return s;
}

const Schema& belt_schema() {
  static const Schema s{"belt", "A restraint: lap belt, shoulder belt, harness or general multi-segment belt.",
      {
          str("name", "Belt name.").req().ident(),
          str("occupant", "Occupant it restrains.").req(),
          enm("type", {"lap", "shoulder_left", "shoulder_right", "harness", "multi"}, "Configuration: "
              "shoulder_left runs over the left shoulder.").req(),
          dict("anchors", anchor_schema(), "Anchors by name: lap_left, lap_right, shoulder (single), "
               "shoulder_left, shoulder_right (harness); multi: any.").req(),
          list_of("path", Kind::String, Q::Dimensionless, "multi: anchor and ellipsoid names in order."),
          qty("buckle_offset", Q::Length, "Webbing length from lap_left to the buckle (SOM-TA).").def("0").ge0(),
          qty("width", Q::Length, "Webbing width.").def("50 mm").gt0(),
          map("webbing", webbing_schema(), "Force-strain law.").req(),
          number("slip_friction", "multi: friction coefficient for slip between segments.").def("0.3").ge0(),
          map("retractor", retractor_schema(), "Retractor."),
      }};
  return s;
}

// ---------------------------------------------------------------------------------------------
// Airbags (sim/airbag, docs/airbag.md).

// The Wayne State bag of the HSRI supplement: Table 1's cards under SI names (symbols in brackets).
const Schema& wsu_airbag_schema() {
  static const Schema s{"wsu_airbag", "The Wayne State airbag of the HSRI 3-D CVS supplement (1977, §2): a "
                        "membrane bag on a collapsing steering column (driver: a sphere) or instrument panel "
                        "(passenger: a cylinder), fixed in the sled frame S (docs/airbag.md).",
      {
          str("name", "Bag name (channels airbag.<name>.*).").req().ident(),
          enm("variant", {"driver", "passenger"}, "driver: sphere on a column (NFLAG 1); passenger: cylinder on "
              "a panel (NFLAG 2).").def("driver"),
          vec3("center", Q::Length, "The bag's centre (X_A, Y_A, Z_A) in S.").req(),
          vec3("axis", Q::Dimensionless, "Unit direction in S from the occupant toward the bag: the report's "
               "vehicle x, along which the torso's travel, rebound and the airbag plane are taken.").def("[1, 0, 0]"),
          str("torso", "The ellipsoid (occupant.ellipsoid) whose centre is the torso c.g. X_T.").req(),
          list_of("bodies", Kind::String, Q::Dimensionless, "Ellipsoids (occupant.ellipsoid) of the contact test "
                  "(2.2) that the airbag plane pushes (2.6); TNE is their number.").req(),
          qty("gas_density", Q::Density, "Initial gas density [rho0].").req().gt0(),
          qty("initial_radius", Q::Length, "Initial radius of the bag [R0].").req().gt0(),
          qty("initial_pressure", Q::Stress, "Initial gauge pressure [P0].").def("0 Pa").ge0(),
          qty("membrane_thickness", Q::Length, "Thickness of the membrane [h].").req().gt0(),
          qty("membrane_modulus", Q::Stress, "Young's modulus of the membrane [E].").req().gt0(),
          qty("rebound_modulus", Q::Stress, "Young's modulus of the membrane on the rebound [ECON].").req().gt0(),
          enm("modulus_switch", {"rebound", "collapse"}, "When E becomes ECON: at rebound (Table 1) or when the "
              "column starts to collapse (§2.5's text).").def("rebound"),
          qty("inflation_start", Q::Time, "Time the bag starts to inflate [TBEG] (before solver.t_end).").req().ge0(),
          qty("inflation_end", Q::Time, "Time the bag stops inflating [TIEG].").req().ge0(),
          qty("inflow", Q::MassFlow, "Inflow mass rate from TBEG to TIEG [C].").req().ge0(),
          number("k", "Ratio of specific heats c_p/c_v of the gas [k].").def("1.4").range(1.0, 2.0),
          qty("torso_half_depth", Q::Length, "Half the depth of the torso [C_T]: the force's onset travel.").req().gt0(),
          qty("torso_width", Q::Length, "passenger: width of the torso [lambda].").gt0(),
          qty("length", Q::Length, "passenger: length of the cylinder [L].").gt0(),
          qty("bottomed_stiffness", Q::LinearStiffness, "Stiffness of the bottomed-out bag [k_B].").req().ge0(),
          qty("max_collapse", Q::Length, "Maximum collapse of the column or panel [CDMAX].").req().ge0(),
          qty("collapse_force", Q::Force, "Collapse load of the column or panel [FMAX].").req().gt0(),
          qty("force_tolerance", Q::Force, "Convergence criterion of the bag-column force balance [FOREPS].").req().gt0(),
          qty("vent_pressure", Q::Stress, "Gauge pressure at which the vent opens [P_v].").def("0 Pa").ge0(),
          qty("vent_area", Q::Area, "Vent hole area [A].").req().ge0(),
          number("discharge", "Discharge coefficient of the vent [B].").req().range(0.0, 1.0),
          qty("full_force_deflection", Q::Length, "Deflection of the airbag plane at which an ellipsoid feels "
              "its full share of the force [delta_eff].").req().gt0(),
          qty("atmosphere", Q::Stress, "Absolute pressure of one atmosphere.").def("101325 Pa").gt0(),
      }};
  return s;
}

const Schema& airbag_deploy_schema() {
  static const Schema s{"airbag_deploy", "When the bag deploys: at a fixed time, or when a crash sensor "
                        "reads the sled's acceleration (give one).",
      {
          qty("time", Q::Time, "Deploys at this time (before solver.t_end).").ge0(),
          qty("acceleration", Q::Acceleration, "Deploys when the magnitude of the sled's acceleration first "
              "reaches this at an accepted step.").gt0(),
          qty("delay", Q::Time, "acceleration: from the sensor firing to the inflator's time zero.").def("0 s").ge0(),
      }};
  return s;
}

const Schema& airbag_inflator_schema() {
  static const Schema s{"airbag_inflator", "The inflator, from a tank test: what it delivers against time "
                        "since deployment.",
      {
          table("mass_flow", Q::Time, Q::MassFlow, "Mass flow into the bag (zero after the last point).").req(),
          table("temperature", Q::Time, Q::Temperature, "Temperature of the gas it delivers (absent: the "
                "ambient temperature)."),
      }};
  return s;
}

const Schema& airbag_gas_schema() {
  static const Schema s{"airbag_gas", "The bag's gas (one ideal gas, calorically perfect) and the atmosphere.",
      {
          number("k", "Ratio of specific heats c_p/c_v (> 1).").def("1.4").range(1.0, 2.0),
          qty("gas_constant", Q::SpecificGasConstant, "Specific gas constant R = c_p − c_v.").def("287.05 J/kg/K").gt0(),
          qty("ambient_pressure", Q::Stress, "Absolute pressure of the atmosphere.").def("101325 Pa").gt0(),
          qty("ambient_temperature", Q::Temperature, "Temperature of the atmosphere and the bag's walls.")
              .def("293.15 K").gt0(),
      }};
  return s;
}

const Schema& airbag_vent_schema() {
  static const Schema s{"airbag_vent", "A vent orifice: isentropic flow, subsonic or choked (docs/airbag.md).",
      {
          str("name", "Vent name.").def("vent"),
          qty("area", Q::Area, "Orifice area.").req().gt0(),
          number("discharge", "Discharge coefficient C_d.").def("0.6").range(0.0, 1.0),
          qty("open_pressure", Q::Stress, "Gauge pressure at and above which it flows (HSRI's P_v).").def("0 Pa").ge0(),
      }};
  return s;
}

const Schema& airbag_schema() {
  static const Schema s{"airbag", "A uniform-pressure gas bag (a control volume) fixed to the sled or the ground, "
                        "pushing on occupant ellipsoids with (p − p_ambient) × contact area.",
      {
          str("name", "Bag name (channels airbag.<name>.*).").req().ident(),
          enm("shape", {"sphere", "ellipsoid"}, "Shape of the unfolded bag.").def("sphere"),
          qty("radius", Q::Length, "sphere: radius of the fully unfolded bag (its volume is the bag's).").gt0(),
          vec3("semi_axes", Q::Length, "ellipsoid: semi-axes of the fully unfolded bag along the axes of S (of W "
               "when attached to the ground)."),
          vec3("center", Q::Length, "Centre of the unfolded bag, in S (or W when attached to the ground).").req(),
          str("attached_to", "sled, ground or belt:<belt name>: riding the middle of that belt's lap line, "
              "center and semi_axes then in the belt's frame (x forward, y along the lap belt, z up; docs/airbag.md).").def("sled"),
          boolean("enabled", "false: the bag is left out of the run (a run without it, by --set).").def("true"),
          list_of("bodies", Kind::String, Q::Dimensionless, "Ellipsoids it can touch, as occupant.ellipsoid; "
                  "occupant.* for all of an occupant's.").req(),
          map("deploy", airbag_deploy_schema(), "When it deploys.").req(),
          map("inflator", airbag_inflator_schema(), "Mass flow and gas temperature.").req(),
          map("gas", airbag_gas_schema(), "Gas and atmosphere."),
          list("vents", airbag_vent_schema(), "Vent orifices."),
          qty("permeability", Q::FabricPermeability, "Fabric leakage: volume flux per unit area and unit pressure "
              "difference over the whole bag surface (Darcy).").def("0 m/s/Pa").ge0(),
          qty("heat_transfer", Q::HeatTransferCoefficient, "Heat-loss coefficient to the walls over the whole bag "
              "surface (0: adiabatic).").def("0 W/m^2/K").ge0(),
      }};
  return s;
}

// ---------------------------------------------------------------------------------------------
// Pulse, solver, output, criteria, test data.

const Schema& six_table_schema() {
  static const Schema s{"pulse_components", "Acceleration tables of the sled in S (any length).",
      {
          table("x", Q::Time, Q::Acceleration, "Longitudinal acceleration (negative decelerates a sled moving +x)."),
          table("y", Q::Time, Q::Acceleration, "Lateral acceleration."),
          table("z", Q::Time, Q::Acceleration, "Vertical acceleration."),
          table("roll", Q::Time, Q::AngularAcceleration, "Roll acceleration φ̈ (SOM-TA's attitude accelerations)."),
          table("pitch", Q::Time, Q::AngularAcceleration, "Pitch acceleration θ̈."),
          table("yaw", Q::Time, Q::AngularAcceleration, "Yaw acceleration ψ̈."),
      }};
  return s;
}

const Schema& attitude_schema() {
  static const Schema s{"attitude", "Initial attitude of the sled/aircraft in W (SOM-TA ψA, θA, φA).",
      {
          qty("yaw", Q::Angle, "Yaw ψ.").def("0 deg"),
          qty("pitch", Q::Angle, "Pitch θ (nose down negative).").def("0 deg"),
          qty("roll", Q::Angle, "Roll φ.").def("0 deg"),
      }};
  return s;
}

const Schema& standard_pulse_schema() {
  static const Schema s{"standard_pulse", "A generated regulatory pulse.",
      {
          enm("name", {"far25.562-test1", "far25.562-test2", "far23.562-test1-first-row",
                       "far23.562-test1-other-rows", "far23.562-test2-first-row", "far23.562-test2-other-rows",
                       "far27.562-test1", "far27.562-test2", "far29.562-test1", "far29.562-test2",
                       "mil-s-58095a-test1", "mil-s-58095a-test2", "mil-s-85510-test1", "mil-s-85510-test2"},
              "Standard and test: a triangular pulse meeting its minima, with the test's seat attitude "
              "(docs/pulses.md).").req(),
          qty("peak", Q::Acceleration, "Override the peak (must still meet the standard)."),
          qty("delta_v", Q::Velocity, "Override the velocity change (must still meet the standard)."),
          boolean("yaw_right", "Test 2: yaw the seat to the right instead of the left.").def("false"),
      }};
  return s;
}

const Schema& pulse_schema() {
  static const Schema s{"pulse", "The crash environment (SOM-TA 4.1.8): attitude, initial velocity, acceleration.",
      {
          map("attitude", attitude_schema(), "Initial attitude."),
          vec3("initial_velocity", Q::Velocity, "Initial velocity of the sled in S.").def("[0, 0, 0]"),
          vec3("attitude_rate", Q::AngularVelocity, "Initial yaw, pitch and roll rates ψ̇, θ̇, φ̇ (SOM-TA).").def("[0, 0, 0]"),
          map("acceleration", six_table_schema(), "Tabulated acceleration."),
          map("standard", standard_pulse_schema(), "A generated standard pulse (instead of tables)."),
      }};
  return s;
}

const Schema& solver_schema() {
  static const Schema s{"solver", "Time integration.",
      {
          qty("t_end", Q::Time, "End time of the simulation.").req().gt0(),
          enm("integrator", {"rk4", "dopri5", "bs3", "adams"}, "rk4: fixed step; dopri5: adaptive 5(4); bs3: "
              "adaptive 3(2) Bogacki-Shampine, half dopri5's evaluations a step, for runs whose dt_max "
              "caps the step (a coupled FE seat); adams: Adams-Moulton 4th-order predictor-corrector "
              "with RK4 start (SOM-TA).").def("dopri5"),
          qty("dt", Q::Time, "Step (rk4) or first step (adaptive).").def("0.0001 s").gt0(),
          qty("dt_min", Q::Time, "Smallest step of the adaptive integrators.").def("1e-7 s").gt0(),
          qty("dt_max", Q::Time, "Largest step of the adaptive integrators.").def("0.0005 s").gt0(),
          number("rtol", "Relative error tolerance.").def("1e-6").gt0(),
          number("atol", "Absolute error tolerance (SI units of each state).").def("1e-8").gt0(),
          integer("threads", "Threads for rendering; results do not depend on it.").def("0").range(0, 256),
      }};
  return s;
}

const Schema& view_schema() {
  static const Schema s{"view", "A named camera view.",
      {
          str("name", "View name (the folder frames/<name>/).").req().ident(),
          enm("preset", {"left", "right", "front", "rear", "top", "oblique", "custom"}, "Direction.").def("left"),
          enm("projection", {"orthographic", "perspective"}, "Projection.").def("orthographic"),
          boolean("ride_on_sled", "The camera is fixed to the sled.").def("false"),
          qty("fov", Q::Angle, "Vertical field of view (perspective), 1 to 170 deg.").def("30 deg")
              .range(1.0 * kDegreeInRadians, 170.0 * kDegreeInRadians),
          qty("visible_height", Q::Length, "Visible height (orthographic); absent: fit the event.").gt0(),
          vec3("eye", Q::Length, "custom: camera position."),
          vec3("target", Q::Length, "custom: point looked at."),
          vec3("up", Q::Dimensionless, "custom: up direction.").def("[0, 0, 1]"),
          integer("width", "Image width in pixels.").def("800").range(16, 8192),
          integer("height", "Image height in pixels.").def("600").range(16, 8192),
          boolean("grid", "Background grid with a scale.").def("true"),
          boolean("traces", "Head, chest and pelvis paths.").def("true"),
          boolean("force_arrows", "Contact-force arrows.").def("false"),
      }};
  return s;
}

const Schema& output_schema() {
  static const Schema s{"output", "What a run writes.",
      {
          qty("print_interval", Q::Time, "Interval of snapshots and frames.").def("0.005 s").gt0(),
          qty("channel_interval", Q::Time, "Sampling interval of the channels.").def("0.0001 s").gt0(),
          list("views", view_schema(), "Camera views (default: one left side view)."),
          list_of("strip_times", Kind::Quantity, Q::Time, "Times of the contact-sheet frames "
                  "(default: 6 evenly spaced)."),
          boolean("frames", "Render frames.").def("true"),
          boolean("animation", "Write animation.glb.").def("true"),
          qty("animation_time_scale", Q::Dimensionless, "Seconds of animation.glb per second of crash (10: slow "
              "motion, 1 s of animation for 0.1 s of crash).").def("1").gt0(),
          qty("film_interval", Q::Time, "Interval of the film frames, apart from the print interval (0.001 s: "
              "high-speed-film spacing); a whole number of channel intervals, at most t_end. Absent: the films "
              "use the print-interval frames.").gt0(),
          boolean("report", "Write report.html and report.pdf.").def("true"),
      }};
  return s;
}

const std::vector<std::string> kRules = {"none",         "far25.562",   "far23.562", "far27.562",
                                         "far29.562",    "mil-s-58095a", "mil-s-85510", "fmvss208",
                                         "fmvss208-5th", "faa-oblique-seat", "somta"};

std::vector<std::string> criterion_ids() {
  std::vector<std::string> ids;
  for (const CriterionInfo& c : criterion_catalogue()) ids.emplace_back(c.id);
  return ids;
}

const Schema& requirement_schema() {
  static const Schema s{"requirement", "A requirement the deck adds to its rule, or one whose limit it replaces "
                        "(docs/criteria.md lists every rule's paragraphs).",
      {
          str("paragraph", "A paragraph of `rule` (its key, e.g. 27.562(c)(7), or its paragraph, which names all "
              "its rows): judged with this entry's limit, title and source where given."),
          enm("rule", kRules, "The rule `paragraph` is of (default: criteria.regulation); a paragraph of another "
              "rule is added to the deck's."),
          enm("criterion", criterion_ids(), "A criterion to judge: a new requirement (instead of a paragraph)."),
          str("id", "Key of a new requirement, in its verdicts' ids (default: the criterion)."),
          str("title", "What it judges, as the verdict table says it."),
          any("limit", "The limit, in the criterion's unit (a force, moment, acceleration, length or a plain "
              "number); absent: the paragraph's own limit, or reported only."),
          str("source", "Where the limit comes from (required with a limit: every limit carries its source)."),
      }};
  return s;
}

const Schema& criteria_schema() {
  static const Schema s{"criteria", "Injury and load criteria and the regulation they are judged by.",
      {
          enm("regulation", kRules, "The rule whose requirements judge the run (docs/criteria.md).").def("far25.562"),
          boolean("dual_upper_torso_straps", "Not used: the dual-strap limit (2,000 lb in total, 25.562(c)(1), "
                  "27.562(c)(6)) applies when the restraint has two or more upper torso straps.").def("false"),
          list("requirements", requirement_schema(), "Requirements added to the rule's, or paragraphs with "
               "another limit."),
      }};
  return s;
}

// SAE J211 class both curves of a comparison are filtered at.
F cfc_key(const char* what) {
  return enm("cfc", {"60", "180", "600", "1000", "none"},
             std::string("SAE J211 channel frequency class both the test and the simulated curve are filtered at "
                         "before they are plotted and rated (none: both unfiltered). ") + what);
}

const Schema& channel_map_schema() {
  static const Schema s{"channel_map", "A measured channel mapped onto a simulated one.",
      {
          str("test", "Test channel: ISO-MME code or CSV column name.").req(),
          str("sim", "Simulated channel name.").req(),
          cfc_key("The class for this channel (default: the entry's cfc)."),
          boolean("cross_plot", "The report adds a cross plot of the channel: the simulated value against the test's at "
                  "each common time, with the line of equality (docs/test-comparison.md).").def("false"),
      }};
  return s;
}

const Schema& validation_schema() {
  static const Schema s{"validation", "What each mapped channel must meet to be called valid (docs/test-comparison.md; "
                        "a threshold set to its bound, e.g. min_rating 0, never fails).",
      {
          number("min_rating", "ISO/TS 18571 overall rating R must exceed it (ISO/TS 18571 Table 2: 'good' above 0.8).")
              .def("0.8").range(0.0, 1.0),
          qty("max_sprague_geers_magnitude", Q::Dimensionless, "|Sprague–Geers M| at most (NCHRP Web-Only Document 179: 40 %).")
              .def("0.4").ge0(),
          qty("max_sprague_geers_phase", Q::Dimensionless, "Sprague–Geers P at most (NCHRP Web-Only Document 179: 40 %).")
              .def("0.4").ge0(),
          qty("max_sprague_geers_combined", Q::Dimensionless, "Sprague–Geers C at most; default: not judged.").ge0(),
          qty("max_peak_difference", Q::Dimensionless, "|simulated peak − test peak| / |test peak| at most; default: not judged.")
              .ge0(),
          qty("max_peak_time_difference", Q::Time, "|time of the simulated peak − time of the test peak| at most; "
              "default: not judged.").ge0(),
          qty("corridor", Q::Dimensionless, "Every simulated sample within ± this fraction of |test peak| of the test; "
              "default: not judged.").gt0(),
      }};
  return s;
}

// The decimal mark of a CSV test file's numbers (sim/core/decimal_mark.h).
F decimal_key() {
  return enm("decimal", {"point", "comma"}, "Decimal mark of a CSV test file's numbers (default: point, or comma when "
             "the cells are separated by ';' and the first decimal number has a comma).");
}

const Schema& test_data_schema() {
  static const Schema s{"test_data", "Measured data to overlay and rate (ISO/TS 18571).",
      {
          str("file", "CSV file or ISO-MME .mme file, relative to the deck.").req(),
          enm("format", {"csv", "iso-mme"}, "File format (default from the extension)."),
          decimal_key(),
          list("channels", channel_map_schema(), "Channel mapping.").req(),
          map("validation", validation_schema(), "Thresholds every mapped channel is judged by."),
          cfc_key("Default: the ISO-MME channel's own class where the file gives one, else none."),
      }};
  return s;
}

const Schema& spring_end_schema() {
  static const Schema s{"spring_end", "One end of a discrete spring.",
      {
          str("body", "sled, or <occupant>.<segment>.").req(),
          vec3("point", Q::Length, "The end in S (sled) or in the segment frame.").def("[0, 0, 0]"),
      }};
  return s;
}

// The seat row ahead (SOM-TA 4.1.7, figure 25; docs/seat-in-front.md). Defaults: a transport
// seat back like the CAMI A83-085 seat's (ASSUMED where the figure is not in the OCR).
const Schema& seat_in_front_schema() {
  static const Schema s{"seat_in_front", "The seat backs of the row ahead (SOM-TA 4.1.7, figure 25): per back the "
                        "top, upper_back, tray_table, lower_back, pan_frame, armrest_left and armrest_right faces, "
                        "placed at `pitch` ahead of this row's back pivot, each touched by every listed occupant "
                        "ellipsoid with impact prediction (docs/seat-in-front.md).",
      {
          qty("pitch", Q::Length, "Row pitch: from this row's seat-back pivot to the same pivot of the row ahead, "
              "along x of S.").req().gt0(),
          vec3("pivot", Q::Length, "This row's seat-back pivot (hinge line) in S; its y is the default back centre.").req(),
          list_of("backs_y", Kind::Quantity, Q::Length, "Centre y of each seat back ahead (absent: the pivot's y)."),
          qty("back_angle", Q::Angle, "The back's lean aft of vertical.").def("16 deg"),
          qty("back_height", Q::Length, "Pivot to the top of the back, along the back.").def("28.5 in").gt0(),
          qty("back_depth", Q::Length, "Fore-aft thickness of the back at its top (the top face).").def("4 in").gt0(),
          qty("rear_offset", Q::Length, "Pivot to the back's rear face, normal to the back.").def("2 in").ge0(),
          qty("width", Q::Length, "Width of each back.").def("17 in").gt0(),
          qty("tray_bottom", Q::Length, "Lower edge of the stowed tray table, along the back from the pivot.")
              .def("9 in").ge0(),
          qty("tray_top", Q::Length, "Upper edge of the stowed tray table, along the back from the pivot.")
              .def("20 in").gt0(),
          qty("frame_depth", Q::Length, "Height of the pan frame's rear face below the pivot.").def("5 in").gt0(),
          qty("armrest_width", Q::Length, "Width of the armrests' rear end faces beside each back.").def("2 in").gt0(),
          qty("armrest_bottom", Q::Length, "Lower edge of the armrest end faces above the pivot.").def("0 in"),
          qty("armrest_top", Q::Length, "Upper edge of the armrest end faces above the pivot.").def("9 in"),
          map("law", law_schema(), "Force law of every surface not in `laws`.").req(),
          dict("laws", law_schema(), "Force law by part name (top, upper_back, tray_table, lower_back, pan_frame, "
               "armrest_left, armrest_right)."),
          list_of("bodies", Kind::String, Q::Dimensionless, "Ellipsoids that may touch the seat in front, as "
                  "occupant.ellipsoid or occupant.* (absent: every ellipsoid of every occupant)."),
          qty("break_over_moment", Q::Moment, "Moment about the pivot at which the back (top, upper_back, "
              "tray_table, lower_back) breaks over forward, a rigid-plastic hinge holding that moment "
              "(absent: the back never yields).").gt0(),
      }};
  return s;
}

const Schema& spring_schema() {
  static const Schema s = with_provenance({"spring", "A discrete nonlinear spring along the line between two points "
      "(a restraint strap, a tether, a bumper): force against deformation with loading and unloading "
      "(docs/springs.md).",
      {
          str("name", "Channel name: spring.<name>.force, .deformation.").req().ident(),
          list("ends", spring_end_schema(), "The two ends.").req(),
          enm("acts_in", {"tension", "compression"}, "tension: pulls the ends together while longer than the free "
              "length (webbing, a cable); compression: pushes them apart while shorter (a crush tube, a bumper).")
              .def("tension"),
          table("loading", Q::Length, Q::Force, "Force against deformation while loading (from 0 at 0).").req(),
          table("unloading", Q::Length, Q::Force, "Force against deformation while unloading (absent: along "
                "`hysteresis_slope`, or elastic without it)."),
          qty("hysteresis_slope", Q::LinearStiffness, "Unloading and reloading slope (absent: elastic, unloading "
              "along the loading table).").gt0(),
          qty("elastic_limit", Q::Length, "Deformation up to which it stays elastic.").def("0").ge0(),
          qty("damping", Q::LinearDamping, "Damping c while deformed: F = F_e + c ẋ, never below 0.").def("0").ge0(),
          qty("free_length", Q::Length, "Length at which it starts to act (absent: the distance between its ends "
              "when the pulse starts, after seating).").gt0(),
      }});
  return s;
}

const Schema& environment_schema() {
  static const Schema s{"environment", "The inertial frame W and the cabin around the seat.",
      {
          qty("gravity", Q::Acceleration, "Gravity, acting along −z of W.").def("1 g").ge0(),
          map("seat_in_front", seat_in_front_schema(), "The seat row ahead (SOM-TA 4.1.7)."),
      }};
  return s;
}

}  // namespace

const Schema& occupant_file_schema() {
  static const Schema s{"occupant_file", "An occupant data file.",
      {map("occupant", occupant_definition_schema(), "The occupant definition.").req()}};
  return s;
}

const Schema& test_map_file_schema() {
  static const Schema s{"test_map_file", "A test mapping file (seatsim report OUT --test FILE --map MAPFILE).",
      {list("channels", channel_map_schema(), "Channel mapping, as in test_data[i].channels.").req(),
       decimal_key(),
       map("validation", validation_schema(), "Thresholds, as in test_data[i].validation."),
       cfc_key("As in test_data[i].cfc.")}};
  return s;
}

const Schema& deck_schema() {
  static const Schema s{"deck", "A seatsim input deck.",
      {
          str("title", "Title printed on every frame and the report.").req(),
          str("description", "What the case is."),
          enm("units", {"SI", "english"}, "SI (m, kg, s, N) or english (in, lbf, s; g = 386.09 in/s²).").def("SI"),
          boolean("confine", "Read files (includes, occupant files, meshes, test data) only from the deck's "
                  "folder tree, by relative paths, as `--confine` does; a deck can only narrow what it may "
                  "read, never widen it.").def("false"),
          map("environment", environment_schema(), "Gravity and the seat row ahead."),
          list("occupants", occupant_schema(), "One to three occupants."),
          map("seat", seat_schema(), "The seat."),
          list("surfaces", surface_schema(), "Contact surfaces: cushions, floor, seat in front, meshes."),
          list("contacts", contact_schema(), "Contact pairs and their force laws."),
          list("belts", belt_schema(), "Restraints."),
          list("airbags", airbag_schema(), "Gas bags (docs/airbag.md)."),
          list("springs", spring_schema(), "Discrete nonlinear springs between body points and the sled (docs/springs.md)."),
          list("wsu_airbags", wsu_airbag_schema(), "Wayne State airbags of the HSRI supplement (docs/airbag.md)."),
          map("pulse", pulse_schema(), "Crash pulse.").req(),
          map("solver", solver_schema(), "Integration settings.").req(),
          map("output", output_schema(), "Outputs."),
          map("criteria", criteria_schema(), "Criteria and limits."),
          list("test_data", test_data_schema(), "Test data to compare with."),
      }};
  return s;
}

}  // namespace sim::deck
