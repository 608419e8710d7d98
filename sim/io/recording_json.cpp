#include "sim/io/recording_json.h"

namespace sim {
namespace {

using json = nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
Eigen::Vector3d vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }
json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(json::array({m(i, 0), m(i, 1), m(i, 2)}));
  return rows;
}
Eigen::Matrix3d mat(const json& j) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = j.at(i).at(k).get<double>();
  return m;
}

const char* kRegionNames[] = {"head", "neck", "torso", "pelvis", "upper_arm", "forearm", "thigh", "lower_leg", "foot", "other"};
const char* kSurfaceNames[] = {"cushion", "floor", "seat_in_front", "headrest", "plane", "footrest"};

template <typename E, size_t N>
E enum_from(const json& j, const char* (&names)[N]) {
  const std::string s = j.get<std::string>();
  for (size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<E>(i);
  throw std::invalid_argument("unknown name '" + s + "'");
}

json view_json(const ViewSpec& v) {
  json j{{"name", v.name}, {"preset", v.preset}, {"perspective", v.perspective}, {"ride_on_sled", v.ride_on_sled},
         {"fov_deg", v.fov_deg}, {"eye", vec(v.eye)}, {"target", vec(v.target)}, {"up", vec(v.up)},
         {"width", v.width}, {"height_px", v.height_px}, {"grid", v.grid}, {"traces", v.traces},
         {"force_arrows", v.force_arrows}};
  if (v.height) j["height"] = *v.height;
  return j;
}

ViewSpec view_from(const json& j) {
  ViewSpec v;
  v.name = j.at("name");
  v.preset = j.at("preset");
  v.perspective = j.at("perspective");
  v.ride_on_sled = j.at("ride_on_sled");
  v.fov_deg = j.at("fov_deg");
  if (j.contains("height")) v.height = j.at("height").get<double>();
  v.eye = vec(j.at("eye"));
  v.target = vec(j.at("target"));
  v.up = vec(j.at("up"));
  v.width = j.at("width");
  v.height_px = j.at("height_px");
  v.grid = j.at("grid");
  v.traces = j.at("traces");
  v.force_arrows = j.at("force_arrows");
  return v;
}

json impacts_json(const std::vector<RunFacts::Impact>& impacts) {
  json out = json::array();
  for (const RunFacts::Impact& i : impacts) out.push_back({{"contact", i.contact}, {"time", i.time}, {"speed", i.speed}});
  return out;
}

}  // namespace

json to_json(const Snapshot& s) {
  json j{{"time", s.time}, {"R_WS", mat(s.R_WS)}, {"p_WS", vec(s.p_WS)}};
  j["bodies"] = json::array();
  for (const SnapBody& b : s.bodies)
    j["bodies"].push_back({{"occupant", b.occupant}, {"name", b.name}, {"parent", b.parent}, {"p_WBcm", vec(b.p_WBcm)},
                           {"R_WB", mat(b.R_WB)}, {"p_WJ", vec(b.p_WJ)}});
  j["ellipsoids"] = json::array();
  for (const SnapEllipsoid& e : s.ellipsoids)
    j["ellipsoids"].push_back({{"occupant", e.occupant}, {"body", e.body}, {"name", e.name},
                               {"region", kRegionNames[static_cast<int>(e.region)]}, {"p_WE", vec(e.p_WE)},
                               {"R_WE", mat(e.R_WE)}, {"semi_axes", vec(e.semi_axes)}});
  j["belts"] = json::array();
  for (const SnapBelt& b : s.belts) {
    json path = json::array();
    for (const auto& p : b.path_W) path.push_back(vec(p));
    j["belts"].push_back({{"name", b.name}, {"path_W", path}, {"force", b.force}, {"width", b.width}});
  }
  j["beams"] = json::array();
  for (const SnapBeam& b : s.beams) {
    json line = json::array();
    for (const auto& p : b.centerline_W) line.push_back(vec(p));
    j["beams"].push_back({{"element", b.element}, {"centerline_W", line}, {"radius", b.radius}, {"stress", b.stress},
                          {"plastic_strain", b.plastic_strain}, {"is_absorber", b.is_absorber},
                          {"yield_allowable", b.yield_allowable}, {"broken_end", b.broken_end}});
  }
  j["surfaces"] = json::array();
  for (const SnapSurface& f : s.surfaces) {
    json corners = json::array();
    for (const auto& c : f.corners_W) corners.push_back(vec(c));
    j["surfaces"].push_back({{"name", f.name}, {"kind", kSurfaceNames[static_cast<int>(f.kind)]},
                             {"corners_W", corners}, {"deflection", f.deflection}});
  }
  j["meshes"] = json::array();
  for (const SnapMesh& m : s.meshes) j["meshes"].push_back({{"mesh", m.mesh}, {"R_WM", mat(m.R_WM)}, {"p_WM", vec(m.p_WM)}});
  j["forces"] = json::array();
  for (const SnapForce& f : s.forces) j["forces"].push_back({{"label", f.label}, {"p_W", vec(f.p_W)}, {"f_W", vec(f.f_W)}});
  if (s.airbags.empty()) return j;  // a run without bags writes what it wrote before them
  j["airbags"] = json::array();
  for (const SnapAirbag& a : s.airbags) {
    json planes = json::array();
    for (const SnapAirbagPlane& p : a.planes) planes.push_back({{"n_W", vec(p.n_W)}, {"offset", p.offset}});
    j["airbags"].push_back({{"name", a.name}, {"p_WO", vec(a.p_WO)}, {"R_WB", mat(a.R_WB)}, {"semi_axes", vec(a.semi_axes)},
                            {"scale", a.scale}, {"planes", planes}});
  }
  return j;
}

Snapshot snapshot_from_json(const json& j) {
  Snapshot s;
  s.time = j.at("time");
  s.R_WS = mat(j.at("R_WS"));
  s.p_WS = vec(j.at("p_WS"));
  for (const json& b : j.at("bodies"))
    s.bodies.push_back({b.at("occupant"), b.at("name"), b.at("parent"), vec(b.at("p_WBcm")), mat(b.at("R_WB")), vec(b.at("p_WJ"))});
  for (const json& e : j.at("ellipsoids"))
    s.ellipsoids.push_back({e.at("occupant"), e.at("body"), e.at("name"), enum_from<BodyRegion>(e.at("region"), kRegionNames),
                            vec(e.at("p_WE")), mat(e.at("R_WE")), vec(e.at("semi_axes"))});
  for (const json& b : j.at("belts")) {
    SnapBelt belt{b.at("name"), {}, b.at("force"), b.at("width")};
    for (const json& p : b.at("path_W")) belt.path_W.push_back(vec(p));
    s.belts.push_back(belt);
  }
  for (const json& b : j.at("beams")) {
    SnapBeam beam{b.at("element"), {}, b.at("radius"), b.at("stress"), b.at("plastic_strain"), b.at("is_absorber"),
                  b.value("yield_allowable", 0.0), b.value("broken_end", -1)};
    for (const json& p : b.at("centerline_W")) beam.centerline_W.push_back(vec(p));
    s.beams.push_back(beam);
  }
  for (const json& f : j.at("surfaces")) {
    SnapSurface surface;
    surface.name = f.at("name");
    surface.kind = enum_from<SurfaceKind>(f.at("kind"), kSurfaceNames);
    for (int i = 0; i < 4; ++i) surface.corners_W[i] = vec(f.at("corners_W").at(i));
    surface.deflection = f.at("deflection");
    s.surfaces.push_back(surface);
  }
  for (const json& m : j.at("meshes")) s.meshes.push_back({m.at("mesh"), mat(m.at("R_WM")), vec(m.at("p_WM"))});
  for (const json& f : j.at("forces")) s.forces.push_back({f.at("label"), vec(f.at("p_W")), vec(f.at("f_W"))});
  if (!j.contains("airbags")) return s;
  for (const json& a : j.at("airbags")) {
    SnapAirbag bag{a.at("name"), vec(a.at("p_WO")), mat(a.at("R_WB")), vec(a.at("semi_axes")), a.at("scale"), {}};
    for (const json& p : a.at("planes")) bag.planes.push_back({vec(p.at("n_W")), p.at("offset")});
    s.airbags.push_back(bag);
  }
  return s;
}

json to_json(const SceneInfo& s) {
  json j{{"title", s.title}, {"subtitle", s.subtitle}, {"seat", s.seat}, {"deck_units", unit_system_name(s.deck_units)},
         {"strip_times", s.strip_times}, {"animation_time_scale", s.animation_time_scale}};
  if (s.film_interval > 0.0) j["film_interval"] = s.film_interval;  // absent without film snapshots
  j["occupants"] = json::array();
  for (const OccupantInfo& o : s.occupants) j["occupants"].push_back({{"name", o.name}, {"model", o.model}, {"mass", o.mass}});
  j["views"] = json::array();
  for (const ViewSpec& v : s.views) j["views"].push_back(view_json(v));
  j["meshes"] = json::array();
  for (const SceneMesh& m : s.meshes) {
    json verts = json::array(), tris = json::array();
    for (const auto& v : m.vertices) verts.push_back({v.x(), v.y(), v.z()});
    for (const auto& t : m.triangles) tris.push_back({t.x(), t.y(), t.z()});
    j["meshes"].push_back({{"name", m.name}, {"source", m.source}, {"vertices", verts}, {"triangles", tris}});
  }
  return j;
}

SceneInfo scene_from_json(const json& j) {
  SceneInfo s;
  s.title = j.at("title");
  s.subtitle = j.at("subtitle");
  s.seat = j.value("seat", std::string());
  s.deck_units = j.at("deck_units") == "english" ? UnitSystem::English : UnitSystem::SI;
  s.strip_times = j.at("strip_times").get<std::vector<double>>();
  s.animation_time_scale = j.value("animation_time_scale", 1.0);  // absent from recordings made before it
  s.film_interval = j.value("film_interval", 0.0);
  for (const json& o : j.at("occupants")) s.occupants.push_back({o.at("name"), o.at("model"), o.at("mass")});
  for (const json& v : j.at("views")) s.views.push_back(view_from(v));
  for (const json& m : j.at("meshes")) {
    SceneMesh mesh{m.at("name"), m.at("source"), {}, {}};
    for (const json& v : m.at("vertices")) mesh.vertices.emplace_back(v.at(0).get<float>(), v.at(1).get<float>(), v.at(2).get<float>());
    for (const json& t : m.at("triangles")) mesh.triangles.emplace_back(t.at(0).get<int>(), t.at(1).get<int>(), t.at(2).get<int>());
    s.meshes.push_back(std::move(mesh));
  }
  return s;
}

json to_json(const RunFacts& f) {
  json j{{"deck_path", f.deck_path}, {"deck_hash", f.deck_hash}, {"program_version", f.program_version},
          {"steps", f.steps}, {"rejected_steps", f.rejected_steps}, {"dt_min", f.dt_min}, {"dt_max", f.dt_max},
          {"t_end", f.t_end}, {"energy_error", f.energy_error}, {"seat_lagged_solves", f.seat_lagged_solves},
          {"seat_coupling", f.seat_coupling}, {"integrator", f.integrator}, {"diverged", f.diverged},
          {"divergence_message", f.divergence_message}, {"interrupted", f.interrupted},
          {"interruption", f.interruption}, {"pulse", f.pulse}, {"initial_loads", f.initial_loads},
          {"impacts", impacts_json(f.impacts)}, {"rule", f.rule}, {"not_applicable", f.not_applicable}};
  if (const auto& c = f.static_collapse)
    j["static_collapse"] = {{"control", c->control}, {"limit_load_factor", c->limit_load_factor},
                            {"limit_load", c->limit_load}, {"control_at_limit", c->control_at_limit},
                            {"limit_passed", c->limit_passed}, {"limit_load_unit", c->limit_load_unit}};
  return j;
}

RunFacts facts_from_json(const json& j) {
  RunFacts f;
  f.deck_path = j.at("deck_path");
  f.deck_hash = j.at("deck_hash");
  f.program_version = j.at("program_version");
  f.steps = j.at("steps");
  f.rejected_steps = j.at("rejected_steps");
  f.dt_min = j.at("dt_min");
  f.dt_max = j.at("dt_max");
  f.t_end = j.at("t_end");
  f.energy_error = j.at("energy_error");
  f.seat_lagged_solves = j.value("seat_lagged_solves", 0L);
  f.seat_coupling = j.value("seat_coupling", std::string());
  f.integrator = j.value("integrator", std::string());
  f.diverged = j.at("diverged");
  f.divergence_message = j.at("divergence_message");
  f.interrupted = j.value("interrupted", false);
  f.interruption = j.value("interruption", std::string());
  f.pulse = j.at("pulse").get<std::map<std::string, std::string>>();
  f.initial_loads = j.at("initial_loads").get<std::map<std::string, double>>();
  for (const json& i : j.value("impacts", json::array()))
    f.impacts.push_back({i.at("contact"), i.at("time"), i.at("speed")});
  f.rule = j.value("rule", std::string());
  f.not_applicable = j.value("not_applicable", std::vector<std::string>());
  if (j.contains("static_collapse")) {
    const json& c = j.at("static_collapse");
    f.static_collapse = RunFacts::StaticCollapse{c.at("control"),          c.at("limit_load_factor"),
                                                 c.at("limit_load"),       c.at("control_at_limit"),
                                                 c.at("limit_passed"),     c.value("limit_load_unit", std::string("N"))};
  }
  return f;
}

json to_json(const CriterionResult& c) {
  json j{{"occupant", c.occupant}, {"id", c.id}, {"label", c.label}, {"value", c.value}, {"unit", c.unit},
         {"higher_is_worse", c.higher_is_worse}, {"regulation", c.regulation}, {"channel", c.channel},
         {"t_start", c.t_start}, {"t_end", c.t_end}};
  if (c.limit) j["limit"] = *c.limit;
  if (c.cfc) j["cfc"] = *c.cfc;
  return j;
}

CriterionResult criterion_from_json(const json& j) {
  CriterionResult c;
  c.occupant = j.at("occupant");
  c.id = j.at("id");
  c.label = j.at("label");
  c.value = j.at("value");
  c.unit = j.at("unit");
  if (j.contains("limit")) c.limit = j.at("limit").get<double>();
  c.higher_is_worse = j.at("higher_is_worse");
  c.regulation = j.at("regulation");
  c.channel = j.at("channel");
  c.t_start = j.at("t_start");
  c.t_end = j.at("t_end");
  if (j.contains("cfc")) c.cfc = j.at("cfc").get<int>();
  return c;
}

namespace {

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
std::optional<double> number_or_empty(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

json to_json(const SectionPeak& p) { return {{"value", p.value}, {"time", p.time}, {"end", p.end}, {"y", p.y}, {"z", p.z}}; }
SectionPeak section_peak_from_json(const json& j) {
  return {j.at("value"), j.at("time"), j.at("end"), j.at("y"), j.at("z")};
}

}  // namespace

json to_json(const Verdict& v) {
  return {{"id", v.id}, {"requirement", v.requirement}, {"title", v.title}, {"value", optional_number(v.value)},
          {"limit", optional_number(v.limit)}, {"unit", v.unit}, {"higher_is_worse", v.higher_is_worse},
          {"pass", v.pass ? json(*v.pass) : json(nullptr)}, {"reported", v.reported}, {"time", v.time},
          {"where", v.where}, {"note", v.note}, {"source", v.source}};
}

Verdict verdict_from_json(const json& j) {
  Verdict v;
  v.id = j.at("id");
  v.requirement = j.at("requirement");
  v.title = j.at("title");
  v.value = number_or_empty(j, "value");
  v.limit = number_or_empty(j, "limit");
  v.unit = j.at("unit");
  v.higher_is_worse = j.at("higher_is_worse");
  if (!j.at("pass").is_null()) v.pass = j.at("pass").get<bool>();
  v.reported = j.value("reported", false);
  v.time = j.at("time");
  v.where = j.at("where");
  v.note = j.at("note");
  v.source = j.value("source", std::string());
  return v;
}

json to_json(const ModelWarning& w) {
  return {{"id", w.id}, {"message", w.message}, {"time", w.time}, {"where", w.where}, {"ratio", w.ratio}};
}

ModelWarning warning_from_json(const json& j) {
  return {j.at("id"), j.at("message"), j.at("time"), j.at("where"), j.at("ratio")};
}

json to_json(const StructureResult& r) {
  const char* seat = r.seat == SeatStructure::FiniteElement ? "fe" : r.seat == SeatStructure::Rigid ? "rigid" : "none";
  json j{{"seat", seat}, {"assessed_until", r.assessed_until}, {"elements", json::array()}, {"attachments", json::array()}};
  for (const ElementMargin& e : r.elements)
    j["elements"].push_back({{"element", e.element}, {"material", e.material}, {"section", e.section},
                             {"declared_elastic", e.declared_elastic}, {"stress", to_json(e.stress)},
                             {"strain", to_json(e.strain)}, {"plastic_strain", e.plastic_strain},
                             {"yield", optional_number(e.yield)}, {"ultimate", optional_number(e.ultimate)},
                             {"elongation", optional_number(e.elongation)},
                             {"yield_for_warning", optional_number(e.yield_for_warning)}});
  j["springback_requested"] = r.springback_requested;
  j["springback_failure"] = r.springback_failure;
  j["permanent_set"] = json::array();
  for (const PermanentSet& p : r.permanent_set)
    j["permanent_set"].push_back({{"name", p.name}, {"node", p.node}, {"direction", p.direction},
                                  {"displacement_S", {p.displacement_S.x(), p.displacement_S.y(), p.displacement_S.z()}},
                                  {"value", p.value}, {"limit", optional_number(p.limit)}});
  for (const AttachmentLoad& a : r.attachments)
    j["attachments"].push_back({{"kind", a.kind}, {"name", a.name},
                                {"force_S", {a.force_S.x(), a.force_S.y(), a.force_S.z()}}, {"peak", a.peak},
                                {"time", a.time}, {"allowable", optional_number(a.allowable)},
                                {"fitting_factor", a.fitting_factor}});
  j["breakable_elements"] = r.breakable_elements;
  j["ruptures"] = json::array();
  for (const RuptureEvent& e : r.ruptures)
    j["ruptures"].push_back({{"element", e.element}, {"end", e.end}, {"cause", e.cause}, {"value", e.value},
                             {"limit", e.limit}, {"unit", e.unit}, {"time", e.time},
                             {"force_S", {e.force_S.x(), e.force_S.y(), e.force_S.z()}}, {"where", e.where}});
  j["absorbers"] = json::array();
  for (const AbsorberStroke& a : r.absorbers)
    j["absorbers"].push_back({{"element", a.element}, {"peak", a.peak}, {"time", a.time},
                              {"available", optional_number(a.available)}, {"bottomed", a.bottomed}});
  return j;
}

StructureResult structure_from_json(const json& j) {
  StructureResult r;
  const std::string seat = j.at("seat");
  r.seat = seat == "fe" ? SeatStructure::FiniteElement : seat == "rigid" ? SeatStructure::Rigid : SeatStructure::None;
  r.assessed_until = j.at("assessed_until");
  for (const json& e : j.at("elements")) {
    ElementMargin m;
    m.element = e.at("element");
    m.material = e.at("material");
    m.section = e.at("section");
    m.declared_elastic = e.at("declared_elastic");
    m.stress = section_peak_from_json(e.at("stress"));
    m.strain = section_peak_from_json(e.at("strain"));
    m.plastic_strain = e.at("plastic_strain");
    m.yield = number_or_empty(e, "yield");
    m.ultimate = number_or_empty(e, "ultimate");
    m.elongation = number_or_empty(e, "elongation");
    m.yield_for_warning = number_or_empty(e, "yield_for_warning");
    r.elements.push_back(m);
  }
  r.springback_requested = j.value("springback_requested", false);
  r.springback_failure = j.value("springback_failure", "");
  for (const json& p : j.value("permanent_set", json::array())) {
    PermanentSet ps;
    ps.name = p.at("name");
    ps.node = p.at("node");
    ps.direction = p.at("direction");
    const json& d = p.at("displacement_S");
    ps.displacement_S = Eigen::Vector3d(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
    ps.value = p.at("value");
    ps.limit = number_or_empty(p, "limit");
    r.permanent_set.push_back(ps);
  }
  for (const json& a : j.at("attachments")) {
    AttachmentLoad l;
    l.kind = a.at("kind");
    l.name = a.at("name");
    const json& f = a.at("force_S");
    l.force_S = Eigen::Vector3d(f[0].get<double>(), f[1].get<double>(), f[2].get<double>());
    l.peak = a.at("peak");
    l.time = a.at("time");
    l.allowable = number_or_empty(a, "allowable");
    l.fitting_factor = a.at("fitting_factor");
    r.attachments.push_back(l);
  }
  r.breakable_elements = j.value("breakable_elements", 0);
  for (const json& e : j.value("ruptures", json::array())) {
    const json& f = e.at("force_S");
    r.ruptures.push_back({e.at("element"), e.at("end"), e.at("cause"), e.at("value"), e.at("limit"), e.at("unit"),
                          e.at("time"), Eigen::Vector3d(f[0].get<double>(), f[1].get<double>(), f[2].get<double>()),
                          e.at("where")});
  }
  for (const json& a : j.value("absorbers", json::array()))
    r.absorbers.push_back({a.at("element"), a.at("peak"), a.at("time"), number_or_empty(a, "available"), a.at("bottomed")});
  return r;
}

namespace {

json to_json(const ValidationThresholds& t) {
  return {{"min_rating", optional_number(t.min_rating)},
          {"max_sg_magnitude", optional_number(t.max_sg_magnitude)},
          {"max_sg_phase", optional_number(t.max_sg_phase)},
          {"max_sg_combined", optional_number(t.max_sg_combined)},
          {"max_peak_difference", optional_number(t.max_peak_difference)},
          {"max_peak_time_difference", optional_number(t.max_peak_time_difference)},
          {"corridor", optional_number(t.corridor)}};
}

ValidationThresholds thresholds_from_json(const json& j) {
  ValidationThresholds t;
  t.min_rating = number_or_empty(j, "min_rating");
  t.max_sg_magnitude = number_or_empty(j, "max_sg_magnitude");
  t.max_sg_phase = number_or_empty(j, "max_sg_phase");
  t.max_sg_combined = number_or_empty(j, "max_sg_combined");
  t.max_peak_difference = number_or_empty(j, "max_peak_difference");
  t.max_peak_time_difference = number_or_empty(j, "max_peak_time_difference");
  t.corridor = number_or_empty(j, "corridor");
  return t;
}

json to_json(const ValidationCheck& c) {
  return {{"metric", c.metric}, {"value", optional_number(c.value)}, {"limit", c.limit}, {"at_least", c.at_least},
          {"unit", c.unit}, {"status", c.status}};
}

ValidationCheck check_from_json(const json& j) {
  return {j.at("metric"), number_or_empty(j, "value"), j.at("limit"), j.at("at_least"), j.at("unit"), j.at("status")};
}

}  // namespace

json to_json(const TestOverlay& t) {
  json j{{"sim_channel", t.sim_channel}, {"test_channel", t.test_channel}, {"source", t.source},
         {"source_sha256", t.source_sha256}, {"unit", t.unit}, {"time", t.time}, {"values", t.values},
         {"sim_values", t.sim_values},
         {"cfc", t.cfc ? json(*t.cfc) : json(nullptr)}, {"cfc_source", t.cfc_source}};
  if (t.rating)
    j["rating"] = {{"corridor", t.rating->corridor}, {"phase", t.rating->phase}, {"magnitude", t.rating->magnitude},
                   {"slope", t.rating->slope}, {"overall", t.rating->overall}, {"grade", t.rating->grade},
                   {"t_start", t.rating->t_start}, {"t_end", t.rating->t_end}, {"step", t.rating->step},
                   {"max_shift", t.rating->max_shift}};
  if (!t.not_rated.empty()) j["not_rated"] = t.not_rated;
  if (t.sprague_geers)
    j["sprague_geers"] = {{"M", t.sprague_geers->magnitude}, {"P", t.sprague_geers->phase}, {"C", t.sprague_geers->combined}};
  if (!t.sg_not_rated.empty()) j["sg_not_rated"] = t.sg_not_rated;
  if (t.peak)
    j["peak"] = {{"test", t.peak->test}, {"test_time", t.peak->test_time}, {"sim", t.peak->sim}, {"sim_time", t.peak->sim_time}};
  j["corridor_deviation"] = optional_number(t.corridor_deviation);
  j["thresholds"] = to_json(t.thresholds);
  j["checks"] = json::array();
  for (const ValidationCheck& c : t.checks) j["checks"].push_back(to_json(c));
  j["verdict"] = t.verdict;
  if (t.cross_plot) j["cross_plot"] = true;
  return j;
}

TestOverlay overlay_from_json(const json& j) {
  TestOverlay t;
  t.sim_channel = j.at("sim_channel");
  t.test_channel = j.at("test_channel");
  t.source = j.at("source");
  t.source_sha256 = j.value("source_sha256", std::string());
  if (j.contains("cfc") && !j.at("cfc").is_null()) t.cfc = j.at("cfc").get<int>();
  t.cfc_source = j.value("cfc_source", std::string("none named"));
  t.unit = j.at("unit");
  t.time = j.at("time").get<std::vector<double>>();
  t.values = j.at("values").get<std::vector<double>>();
  if (j.contains("sim_values")) t.sim_values = j.at("sim_values").get<std::vector<double>>();
  if (j.contains("rating")) {
    const json& r = j.at("rating");
    t.rating = CorrelationRating{r.at("corridor"), r.at("phase"), r.at("magnitude"), r.at("slope"), r.at("overall"),
                                 r.at("grade"), r.value("t_start", 0.0), r.value("t_end", 0.0), r.value("step", 0.0),
                                 r.value("max_shift", 0.0)};
  }
  t.not_rated = j.value("not_rated", std::string());
  if (j.contains("sprague_geers")) {
    const json& s = j.at("sprague_geers");
    t.sprague_geers = SpragueGeers{s.at("M"), s.at("P"), s.at("C")};
  }
  t.sg_not_rated = j.value("sg_not_rated", std::string());
  if (j.contains("peak")) {
    const json& p = j.at("peak");
    t.peak = PeakComparison{p.at("test"), p.at("test_time"), p.at("sim"), p.at("sim_time")};
  }
  t.corridor_deviation = number_or_empty(j, "corridor_deviation");
  // A recording written before the validation metrics keeps ISO/TS 18571's rating and no thresholds.
  if (j.contains("thresholds")) t.thresholds = thresholds_from_json(j.at("thresholds"));
  else t.thresholds = ValidationThresholds{std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt,
                                           std::nullopt, std::nullopt};
  for (const json& c : j.value("checks", json::array())) t.checks.push_back(check_from_json(c));
  t.verdict = j.value("verdict", std::string("reported"));
  t.cross_plot = j.value("cross_plot", false);
  return t;
}

}  // namespace sim
