// Occupants: a standard model by name, a model file, or an inline definition (the format of
// data/occupants/*.yaml, docs/occupant-format.md), placed in the sled.
#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

using Functions = std::map<std::string, Value>;

// A named function of the occupant file as a table of the quantities its use implies.
Table1D function_table(const Value& ref, const Functions& functions, sim::Quantity x, sim::Quantity y) {
  const std::string name = ref.text();
  const auto it = functions.find(name);
  if (it == functions.end()) {
    std::string known;
    for (const auto& [n, v] : functions) known += (known.empty() ? "" : ", ") + n;
    ref.fail("no function '" + name + "' (functions: " + (known.empty() ? "none" : known) + ")");
  }
  return it->second.table_as(x, y, Table1D::Outside::Linear);
}

ResistanceSpec read_resistance(const Value& v, const Functions& functions) {
  using Q = sim::Quantity;
  ResistanceSpec r;
  if (!v.present()) return r;
  r.model = v["model"].choice();
  if (v["stiffness"].present()) r.stiffness = v["stiffness"].quantity();
  r.damping = v["damping"].quantity();
  r.friction = v["friction"].quantity();
  std::set<int> dofs_seen;
  for (const Value& d : v["dofs"].items()) {
    DofResistanceSpec dof;
    const std::string name = d["dof"].choice();
    dof.dof = name == "phi" ? 0 : name == "theta" ? 1 : 2;
    if (!dofs_seen.insert(dof.dof).second) d["dof"].fail("degree of freedom '" + name + "' given twice");
    dof.loading = function_table(d["loading"], functions, Q::Angle, Q::Moment);
    if (d["unloading"].present()) dof.unloading = function_table(d["unloading"], functions, Q::Angle, Q::Moment);
    dof.damping = d["damping"].quantity();
    dof.friction = d["friction"].quantity();
    r.dofs.push_back(std::move(dof));
  }
  if (v["flexion"].present()) r.flexion = function_table(v["flexion"], functions, Q::Angle, Q::Moment);
  if (v["torsion"].present()) r.torsion = function_table(v["torsion"], functions, Q::Angle, Q::Moment);
  r.friction_torque = v["friction_torque"].optional_quantity();
  if (v["hold"].present()) r.hold_g = v["hold"]["g"].number();
  r.cubic_start = v["cubic_start"].optional_quantity();
  r.limit_torque = v["limit_torque"].optional_quantity();
  r.limit_stiffness = v["limit_stiffness"].optional_quantity();
  r.muscle_tone = v["muscle_tone"].optional_quantity();
  r.release_angle = v["release_angle"].optional_quantity();
  if (r.model == "tabulated" && r.dofs.empty()) v.fail("a tabulated resistance needs 'dofs'");
  if (r.model == "flexion_torsion" && (!r.flexion || !r.torsion)) v.fail("a flexion_torsion resistance needs flexion and torsion");
  if (r.model == "somta_dummy" && r.friction_torque && r.hold_g) v.fail("give friction_torque or hold, not both");
  return r;
}

ExponentialLawSpec read_exponential(const Value& v) {
  return {v["A"].quantity(), v["b"].quantity(), v["C0"].quantity()};
}

JointSpec read_joint(const Value& v, const Functions& functions) {
  JointSpec j;
  j.name = v["name"].text();
  j.number = v["number"].present() ? static_cast<int>(v["number"].integer()) : 0;
  j.type = v["type"].choice();
  j.p_PJ = v["in_parent"].vec3();
  j.p_BJ = v["in_child"].vec3();
  if (v["frame_in_parent"].present()) j.R_PJp = v["frame_in_parent"].rotation();
  if (v["frame_in_child"].present()) j.R_BJc = v["frame_in_child"].rotation();
  j.axis = v["axis"].vec3();
  if (j.axis.norm() < 1e-9) v["axis"].fail("the axis must not be zero");
  j.axis.normalize();
  j.coordinate = v["coordinate"].available() ? v["coordinate"].text() : "";
  j.reference_angle = v["reference_angle"].quantity();
  j.limit_angle = v["limit_angle"].optional_quantity();
  j.resistance = read_resistance(v["resistance"], functions);
  if (j.type == "arc_beam") {
    if (!v["beam"].present()) v.fail("an arc_beam joint needs 'beam'");
    const Value b = v["beam"];
    j.beam = ArcBeamSpec{b["arc_length"].quantity(), b["offset_parent"].quantity(), b["offset_child"].quantity(),
                         read_exponential(b["axial"]), read_exponential(b["bending"])};
  } else if (v["beam"].present()) {
    v["beam"].fail("only an arc_beam joint has a beam");
  }
  return j;
}

// The region of a contact surface from its segment's name, when the file does not say.
std::string region_from(const std::string& segment) {
  auto has = [&](const char* s) { return segment.find(s) != std::string::npos; };
  if (has("head")) return "head";
  if (has("neck")) return "neck";
  if (has("upper_arm")) return "upper_arm";
  if (has("lower_arm") || has("forearm")) return "forearm";
  if (has("upper_leg") || has("thigh")) return "thigh";
  if (has("lower_leg")) return "lower_leg";
  if (has("foot")) return "foot";
  if (has("lower_torso") || has("pelvis")) return "pelvis";
  if (has("torso") || has("spine") || has("chest")) return "torso";
  return "other";
}

EllipsoidSpec read_ellipsoid(const Value& v, const std::string& segment, const Functions& functions) {
  EllipsoidSpec e;
  e.name = v["name"].text();
  e.shape = v["shape"].choice();
  e.p_BE = v["center"].vec3();
  if (e.shape == "ellipsoid") {
    if (!v["semi_axes"].present()) v.fail("an ellipsoid needs semi_axes");
    e.semi_axes = v["semi_axes"].vec3();
    if ((e.semi_axes.array() <= 0.0).any()) v["semi_axes"].fail("expected three positive semi-axes");
  } else {
    if (!v["radius"].present()) v.fail("a " + e.shape + " needs a radius");
    const double r = v["radius"].quantity();
    double half = r;
    if (e.shape == "cylinder") {
      if (!v["half_length"].present()) v.fail("a cylinder needs half_length");
      half = v["half_length"].quantity();
    }
    e.semi_axes = {r, r, half};
  }
  if (v["orientation"].present()) e.R_BE = v["orientation"].rotation();
  e.degree = v["degree"].number();
  if (v["stiffness"].present())
    e.stiffness = function_table(v["stiffness"], functions, sim::Quantity::Length, sim::Quantity::Force);
  e.region = v["region"].present() ? v["region"].choice() : region_from(segment);
  return e;
}

SegmentSpec read_segment(const Value& v, const std::vector<SegmentSpec>& earlier, double gravity,
                         const Functions& functions) {
  SegmentSpec s;
  s.name = v["name"].text();
  for (const SegmentSpec& e : earlier)
    if (e.name == s.name) v["name"].fail("duplicate segment name '" + s.name + "'");
  s.number = v["number"].present() ? static_cast<int>(v["number"].integer()) : 0;
  const bool has_mass = v["mass"].present(), has_weight = v["weight"].present();
  if (has_mass == has_weight) v.fail(has_mass ? "give mass or weight, not both" : "missing mass (or weight)");
  s.mass = has_mass ? v["mass"].quantity() : v["weight"].quantity() / gravity;
  s.p_BBcm = v["com"].vec3();
  s.inertia = v["inertia"].vec3();
  if ((s.inertia.array() <= 0.0).any()) v["inertia"].fail("expected three positive principal moments of inertia");
  const Eigen::Vector3d& I = s.inertia;
  // Principal moments of a real body obey the triangle inequality (1e-9 relative: round-off of data).
  for (int i = 0; i < 3; ++i)
    if (I[i] > (I[(i + 1) % 3] + I[(i + 2) % 3]) * (1 + 1e-9))
      v["inertia"].fail("principal moments violate the triangle inequality (Ixx <= Iyy + Izz and so on)");
  s.inertia_products = v["inertia_products"].vec3();
  if (v["inertia_frame"].present()) s.R_BI = v["inertia_frame"].rotation();
  s.length = v["length"].optional_quantity();
  const bool root = v["parent"].node().IsNull();
  if (!root) {
    const std::string parent = v["parent"].text();
    for (size_t i = 0; i < earlier.size(); ++i)
      if (earlier[i].name == parent) s.parent = static_cast<int>(i);
    if (s.parent < 0) v["parent"].fail("no earlier segment '" + parent + "' (parents must come before children)");
    if (!v["joint"].present()) v.fail("missing joint (every segment but the root has one)");
    s.joint = read_joint(v["joint"], functions);
    if (s.joint->type == "free") v["joint"]["type"].fail("only the root moves freely");
  } else if (v["joint"].present()) {
    v["joint"].fail("the root segment moves freely; give it no joint");
  }
  for (const Value& e : v["ellipsoids"].items()) s.ellipsoids.push_back(read_ellipsoid(e, s.name, functions));
  s.assumed = v["assumed"].available() && v["assumed"].flag();
  s.note = v["note"].available() ? v["note"].text() : "";
  return s;
}

// A joint's angles or rates (quantity q): a hinge and an arc beam (its bending) take one value,
// 3-DOF joints three (`three`, e.g. "[φ, θ, ψ]"); a fixed joint takes none.
Eigen::Vector3d joint_values(const Value& v, const JointSpec& joint, sim::Quantity q, const std::string& what,
                             const std::string& three) {
  const YAML::Node& n = v.node();
  const bool one = joint.type == "hinge" || joint.type == "arc_beam";
  const bool three_dof = joint.type == "ball" || joint.type == "cardan" || joint.type == "flexion_torsion";
  if (!one && !three_dof) v.fail("joint '" + joint.name + "' (" + joint.type + ") takes no " + what + "s");
  if (one) {
    if (!n.IsScalar())
      v.fail(joint.type + " '" + joint.name + "' takes one " + what + ", found " + (n.IsSequence() ? "a list" : "a mapping"));
    return {v.child_quantity(n, q), 0.0, 0.0};
  }
  if (!n.IsSequence() || n.size() != 3) v.fail("joint '" + joint.name + "' takes " + three);
  return {v.child_quantity(n[0], q), v.child_quantity(n[1], q), v.child_quantity(n[2], q)};
}

// A stored posture's or the deck's joint angles: one angle, or [φ, θ, ψ] for 3-DOF joints.
Eigen::Vector3d joint_angles(const Value& v, const JointSpec& joint) {
  return joint_values(v, joint, sim::Quantity::Angle, "angle", "[φ, θ, ψ]");
}

const JointSpec* find_joint(const OccupantModelSpec& m, const std::string& name) {
  for (const SegmentSpec& s : m.segments)
    if (s.joint && s.joint->name == name) return &*s.joint;
  return nullptr;
}

std::string joint_names(const OccupantModelSpec& m) {
  std::string known;
  for (const SegmentSpec& s : m.segments)
    if (s.joint) known += (known.empty() ? "" : ", ") + s.joint->name;
  return known;
}

PostureSpec read_posture(const Value& v, const OccupantModelSpec& m) {
  PostureSpec p;
  p.mode = v["mode"].choice();
  p.root_position = v["root_position"].vec3();
  for (const auto& [segment, rotation] : v["segments"].entries()) {
    if (m.find_segment(segment) < 0) rotation.fail("no segment '" + segment + "'");
    p.segments[segment] = rotation.rotation();
  }
  for (const auto& [joint, angles] : v["joints"].entries()) {
    const JointSpec* j = find_joint(m, joint);
    if (!j) angles.fail("no joint '" + joint + "' (joints: " + joint_names(m) + ")");
    p.joints[joint] = joint_angles(angles, *j);
  }
  if (p.mode == "absolute" && !p.joints.empty()) v["joints"].fail("an absolute posture gives segments, not joints");
  return p;
}

// A belt zone: a segment and its two landmarks, which must not coincide.
BeltZoneSpec read_belt_zone(const Value& v, const OccupantModelSpec& m, const char* low, const char* high) {
  BeltZoneSpec z;
  z.segment = m.find_segment(v["segment"].text());
  if (z.segment < 0) v["segment"].fail("no segment '" + v["segment"].text() + "'");
  z.p_low = v[low].vec3();
  z.p_high = v[high].vec3();
  if (v["fit"].present()) z.p_fit = v["fit"].vec3();
  if ((z.p_high - z.p_low).norm() < 1e-6) v[high].fail(std::string("must differ from ") + low + " (they bound the zone)");
  return z;
}


// A body point whose motion is written as channels. Its name must not give a channel that an
// accelerometer, a load cell or the seat pan of the same occupant already writes.
OutputPointSpec read_output_point(const Value& v, const OccupantSpec& o) {
  OutputPointSpec p;
  p.name = v["name"].text();
  std::set<std::string> taken{"seat_pan"};
  for (const AccelerometerSpec& a : o.model.accelerometers) taken.insert(a.name);
  for (const LoadCellSpec& c : o.model.load_cells) taken.insert(c.name);
  for (const OutputPointSpec& other : o.output_points) taken.insert(other.name);
  if (taken.count(p.name)) v["name"].fail("'" + p.name + "' already names a channel of occupant '" + o.name + "'");
  p.segment = o.model.find_segment(v["segment"].text());
  if (p.segment < 0) v["segment"].fail("occupant model '" + o.model.name + "' has no segment '" + v["segment"].text() + "'");
  p.p_GQ = v["point"].vec3();
  p.relative_to_sled = v["frame"].choice() == "sled";
  if (v["quantities"].present()) {
    p.position = p.velocity = p.acceleration = false;
    for (const Value& q : v["quantities"].items()) {
      const std::string name = q.text();
      bool& flag = name == "position" ? p.position : name == "velocity" ? p.velocity : p.acceleration;
      if (name != "position" && name != "velocity" && name != "acceleration")
        q.fail("expected position, velocity or acceleration, found '" + name + "'");
      flag = true;
    }
    if (!p.position && !p.velocity && !p.acceleration) v["quantities"].fail("expected at least one quantity");
  }
  const std::string cfc = v["cfc"].choice();
  p.cfc = cfc == "none" ? 0 : std::stoi(cfc);
  return p;
}

}  // namespace

OccupantModelSpec read_occupant_model(const Value& d, double gravity) {
  OccupantModelSpec m;
  m.name = d["name"].text();
  m.description = d["description"].available() ? d["description"].text() : "";
  m.source = d["source"].available() ? d["source"].text() : "";
  m.kind = d["kind"].choice();
  m.planar = d["planar"].present();
  Functions functions;
  for (const auto& [name, f] : d["functions"].entries()) functions.emplace(name, f);
  // A definition in english units states weights at its own g (386.09 in/s^2).
  const double g = d.units() == UnitSystem::English ? kEnglishGravity : gravity;
  for (const Value& s : d["segments"].items()) m.segments.push_back(read_segment(s, m.segments, g, functions));
  int roots = 0;
  for (const SegmentSpec& s : m.segments) roots += s.parent < 0;
  if (roots != 1) d["segments"].fail("expected exactly one root segment (parent ~), found " + std::to_string(roots));
  std::set<std::string> ellipsoids, joints;
  for (const SegmentSpec& s : m.segments) {
    for (const EllipsoidSpec& e : s.ellipsoids)
      if (!ellipsoids.insert(e.name).second) d["segments"].fail("duplicate ellipsoid name '" + e.name + "'");
    if (s.joint && !joints.insert(s.joint->name).second) d["segments"].fail("duplicate joint name '" + s.joint->name + "'");
  }
  const char* total_key = d["total_weight"].present() ? "total_weight" : "total_mass";
  if (d["total_weight"].present() && d["total_mass"].present()) d.fail("give total_mass or total_weight, not both");
  m.stated_total_mass = d[total_key].optional_quantity();
  if (d["total_weight"].present()) *m.stated_total_mass /= g;
  // The source's stated total and the segments' sum agree to 1 % (the printed masses' rounding).
  if (m.stated_total_mass && std::abs(m.total_mass() - *m.stated_total_mass) > 0.01 * *m.stated_total_mass)
    d[total_key].fail("the segments sum to " + std::to_string(m.total_mass()) + " kg, not the stated " +
                         std::to_string(*m.stated_total_mass) + " kg");
  for (const Value& a : d["accelerometers"].items()) {
    AccelerometerSpec acc;
    acc.name = a["name"].text();
    acc.segment = m.find_segment(a["segment"].text());
    if (acc.segment < 0) a["segment"].fail("no segment '" + a["segment"].text() + "'");
    acc.p_BA = a["point"].vec3();
    m.accelerometers.push_back(acc);
  }
  for (const Value& c : d["load_cells"].items()) {
    LoadCellSpec cell;
    cell.name = c["name"].text();
    const std::string joint = c["joint"].text();
    cell.child_segment = -1;
    for (size_t i = 0; i < m.segments.size(); ++i)
      if (m.segments[i].joint && m.segments[i].joint->name == joint) cell.child_segment = static_cast<int>(i);
    if (cell.child_segment < 0) c["joint"].fail("no joint '" + joint + "' (joints: " + joint_names(m) + ")");
    cell.mount_is_child = c["mount"].choice() == "child";
    if (c["axis"].present()) {
      cell.axis = c["axis"].vec3();
      if (cell.axis->norm() < 1e-9) c["axis"].fail("the axis must not be zero");
      cell.axis->normalize();
    }
    m.load_cells.push_back(cell);
  }
  if (d["belt_zones"]["shoulder"].present()) m.shoulder_zone = read_belt_zone(d["belt_zones"]["shoulder"], m, "neck", "tip");
  if (d["belt_zones"]["pelvis"].present()) m.pelvis_zone = read_belt_zone(d["belt_zones"]["pelvis"], m, "thigh", "iliac_crest");
  if (d["reference_posture"].present()) m.reference_posture = read_posture(d["reference_posture"], m);
  if (d["initial_posture"].present()) m.initial_posture = read_posture(d["initial_posture"], m);
  for (const Value& c : d["corrections"].items()) m.corrections.push_back(c.text());
  m.assumed = d["assumed"].available() && d["assumed"].flag();
  return m;
}

OccupantSpec read_occupant(const Value& v, const LoadOptions& options, LoadContext& context) {
  OccupantSpec o;
  o.name = v["name"].text();
  const Value model = v["model"];
  if (model.node().IsMap()) {
    o.model_name = "inline";
    o.model = read_occupant_model(model, kStandardGravity);
  } else {
    const std::string name = model.text();
    const bool is_path = name.find('/') != std::string::npos || name.ends_with(".yaml") || name.ends_with(".yml");
    const std::filesystem::path file = is_path ? std::filesystem::path(name) : options.data_dir / "occupants" / (name + ".yaml");
    if (!is_path && !std::filesystem::exists(file)) {
      std::string known;
      for (const std::string& s : standard_occupants(options.data_dir)) known += (known.empty() ? "" : ", ") + s;
      model.fail("no standard occupant '" + name + "' (known: " + (known.empty() ? "none installed" : known) + ")");
    }
    std::filesystem::path resolved;
    const YAML::Node root = context.load(file, is_path ? model.file() : std::filesystem::path(), model.where(),
                                         model.path(), &resolved);
    const Value file_root = Value::root(root, resolved, occupant_file_schema(), UnitSystem::SI, &context);
    validate(file_root);
    o.model_name = name;
    o.model = read_occupant_model(file_root["occupant"], kStandardGravity);
    o.model.file = resolved;
  }
  o.place = static_cast<int>(v["place"].integer());
  if (v["seat_pan_node"].present()) o.seat_pan_node = static_cast<int>(v["seat_pan_node"].integer());
  if (v["posture"].present()) {
    o.posture = v["posture"].choice();
    if (o.posture == "initial" && !o.model.initial_posture)
      v["posture"].fail("occupant model '" + o.model.name + "' has no initial posture");
  } else {
    o.posture = o.model.initial_posture ? "initial" : "reference";
  }
  const Value pos = v["position"];
  o.p_SP = pos["pelvis"].vec3();
  o.orientation = pos["orientation"].vec3();
  o.v_SP = pos["velocity"].vec3();
  for (const auto& [joint, angles] : pos["joints"].entries()) {
    const JointSpec* j = find_joint(o.model, joint);
    if (!j) angles.fail("occupant model '" + o.model.name + "' has no joint '" + joint + "' (joints: " + joint_names(o.model) + ")");
    o.joint_angles[joint] = joint_angles(angles, *j);
  }
  o.w_SP = pos["angular_velocity"].vec3();
  for (const auto& [joint, rates] : pos["joint_rates"].entries()) {
    const JointSpec* j = find_joint(o.model, joint);
    if (!j) rates.fail("occupant model '" + o.model.name + "' has no joint '" + joint + "' (joints: " + joint_names(o.model) + ")");
    if (j->resistance.model == "locked") rates.fail("joint '" + joint + "' is locked: it takes no rate");
    o.joint_rates[joint] = joint_values(rates, *j, sim::Quantity::AngularVelocity, "rate", "[ωx, ωy, ωz]");
  }
  for (const Value& point : v["output_points"].items()) o.output_points.push_back(read_output_point(point, o));
  const Value seating = v["seating"];
  o.seating = seating["method"].choice();
  o.seating_duration = seating["duration"].quantity();
  o.seating_residual_speed = seating["residual_speed"].quantity();
  return o;
}

}  // namespace sim::deck
