// Surfaces, contacts and belts: what pushes on the occupant.
#include <Eigen/Geometry>

#include "sim/deck/readers.h"

namespace sim::deck {

std::vector<std::string> expand_bodies(const Value& list, const std::vector<OccupantSpec>& occupants) {
  std::vector<std::string> out;
  for (const Value& item : list.items()) {
    const std::string ref = item.text();
    const size_t dot = ref.find('.');
    if (dot == std::string::npos) item.fail("expected occupant.ellipsoid, found '" + ref + "'");
    const std::string occ = ref.substr(0, dot), ell = ref.substr(dot + 1);
    const OccupantSpec* o = nullptr;
    for (const OccupantSpec& c : occupants)
      if (c.name == occ) o = &c;
    if (!o) item.fail("no occupant '" + occ + "'");
    bool found = false;
    for (const SegmentSpec& s : o->model.segments)
      for (const EllipsoidSpec& e : s.ellipsoids)
        if (ell == "*" || e.name == ell) {
          out.push_back(occ + "." + e.name);
          found = true;
        }
    if (!found) item.fail("occupant '" + occ + "' (" + o->model.name + ") has no ellipsoid '" + ell + "'");
  }
  return out;
}

LawSpec read_law(const Value& v) {
  LawSpec law;
  law.type = v["type"].choice();
  auto need = [&](const char* key) {
    if (!v[key].present()) v.fail("the " + law.type + " law needs '" + key + "'");
    return v[key].quantity();
  };
  law.damping = v["damping"].quantity();
  law.C0 = v["C0"].quantity();
  if (law.type == "exponential") {
    law.A = need("A");
    law.b = need("b");
  } else if (law.type == "linear") {
    law.stiffness = need("stiffness");
  } else if (law.type == "tabulated") {
    if (!v["loading"].present()) v.fail("a tabulated law needs 'loading'");
    law.loading = v["loading"].table(Table1D::Outside::Linear);
    if (v["unloading"].present()) law.unloading = v["unloading"].table(Table1D::Outside::Linear);
    law.hysteresis_slope = v["hysteresis_slope"].optional_quantity();
  } else {
    law.crush_stress = need("crush_stress");
    law.thickness = need("thickness");
    law.backing_stiffness = v["backing_stiffness"].optional_quantity();
    law.radius = v["radius"].optional_quantity();
    law.yield_strain = v["yield_strain"].number();
    law.densification_strain = v["densification_strain"].number();
    if (!(law.densification_strain > law.yield_strain))
      v["densification_strain"].fail("expected densification_strain > yield_strain");
    law.densification_modulus = v["densification_modulus"].quantity();
    law.foam_unloading_slope = v["unloading_slope"].optional_quantity();
  }
  return law;
}

SurfaceSpec read_surface(const Value& v) {
  SurfaceSpec s;
  s.name = v["name"].text();
  s.kind = v["kind"].choice();
  const bool corners = v["corners"].present(), mesh = v["mesh"].present(), nodes = v["seat_nodes"].present();
  if (corners + mesh + nodes != 1)
    v.fail(corners + mesh + nodes > 1 ? "give one of corners, mesh or seat_nodes" : "a surface needs corners, a mesh or seat_nodes");
  for (const Value& n : v["seat_nodes"].items()) s.seat_nodes.push_back(static_cast<int>(n.integer()));
  if (nodes && s.seat_nodes.size() != 4) v["seat_nodes"].fail("expected 4 seat nodes, found " + std::to_string(s.seat_nodes.size()));
  if (corners) {
    for (const Value& c : v["corners"].items()) s.corners.push_back(c.vec3());
    if (s.corners.size() != 3) v["corners"].fail("expected 3 corners, found " + std::to_string(s.corners.size()));
    if ((s.corners[1] - s.corners[0]).cross(s.corners[2] - s.corners[0]).norm() < 1e-12)
      v["corners"].fail("the three corners lie on one line");
  } else if (mesh) {
    s.mesh = (v.file().parent_path() / v["mesh"].text()).lexically_normal();
    if (!std::filesystem::exists(s.mesh)) v["mesh"].fail("cannot find mesh file '" + s.mesh.string() + "'");
    (void)v["mesh"].named_file(kMaxMeshBytes);
  }
  s.mesh_scale = v["mesh_scale"].quantity();
  s.mesh_offset = v["mesh_offset"].vec3();
  s.thickness = v["thickness"].quantity();
  s.overhang = v["overhang"].quantity();
  s.attached_to = v["attached_to"].text();
  return s;
}

ContactSpec read_contact(const Value& v, const std::vector<OccupantSpec>& occupants) {
  ContactSpec c;
  c.bodies = expand_bodies(v["bodies"], occupants);
  const bool surface = v["surface"].present(), other = v["other"].present();
  if (surface == other) v.fail(surface ? "give surface or other, not both" : "a contact needs a surface or other");
  if (surface) c.surface = v["surface"].text();
  if (other) c.other = expand_bodies(v["other"], occupants);
  c.name = v["name"].available() ? v["name"].text() : (c.bodies.front() + "/" + (surface ? c.surface : c.other.front()));
  c.law = read_law(v["law"]);
  if (v["friction"].present())
    c.friction = FrictionSpec{v["friction"]["coefficient"].number(), v["friction"]["slip_speed"].quantity()};
  c.predict_impact = v["predict_impact"].flag();
  return c;
}

BeltSpec read_belt(const Value& v) {
  BeltSpec b;
  b.name = v["name"].text();
  b.occupant = v["occupant"].text();
  b.type = v["type"].choice();
  for (const auto& [name, a] : v["anchors"].entries()) b.anchors[name] = AnchorSpec{a["position"].vec3(), a["attached_to"].text(), read_load_allowable(a)};
  auto need_anchor = [&](const char* name) {
    if (!b.anchors.count(name)) v["anchors"].fail("a " + b.type + " belt needs anchor '" + name + "'");
  };
  if (b.type != "multi") {
    need_anchor("lap_left");
    need_anchor("lap_right");
  }
  if (b.type == "shoulder_left" || b.type == "shoulder_right") need_anchor("shoulder");
  if (b.type == "harness") {
    need_anchor("shoulder_left");
    need_anchor("shoulder_right");
  }
  for (const Value& p : v["path"].items()) b.path.push_back(p.text());
  if (b.type == "multi" && b.path.size() < 2) v["path"].fail("a multi belt needs a path of at least 2 points");
  b.buckle_offset = v["buckle_offset"].quantity();
  b.width = v["width"].quantity();
  const Value w = v["webbing"];
  b.webbing = w["loading"].table(Table1D::Outside::Linear);
  if (b.webbing.x().front() < 0.0) w["loading"].fail("webbing strain must start at 0 or above");
  for (size_t i = 1; i < b.webbing.size(); ++i)
    if (b.webbing.y()[i] < b.webbing.y()[i - 1]) w["loading"].fail("webbing force must not fall with strain: point " + std::to_string(i) + " has less force than point " + std::to_string(i - 1));
  b.unloading_slope = w["unloading_slope"].optional_quantity();
  b.slack = w["slack"].quantity();
  b.chest_friction = w["chest_friction"].number();
  b.slip_friction = v["slip_friction"].number();
  if (v["retractor"].present()) {
    const Value r = v["retractor"];
    BeltSpec::Retractor ret;
    ret.at = r["at"].text();
    if (!b.anchors.count(ret.at)) r["at"].fail("no anchor '" + ret.at + "' in this belt");
    ret.lock_time = r["lock_time"].optional_quantity();
    ret.lock_acceleration = r["lock_acceleration"].quantity();
    if (r["payout"].present()) ret.payout = r["payout"].table(Table1D::Outside::Hold);
    b.retractor = ret;
  }
  return b;
}

}  // namespace sim::deck
