// The seat: rigid places or the finite-element beam structure.
#include <set>

#include "sim/core/number_text.h"
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

void check_codes(const Value& v, const std::string& codes) {
  if (codes.size() != 6 || codes.find_first_not_of("01") != std::string::npos)
    v.fail("expected six codes of 0 and 1 (u v w θx θy θz), found '" + codes + "'");
}

MaterialSpec read_material(const Value& v) {
  MaterialSpec m;
  m.name = v["name"].text();
  m.E = v["E"].quantity();
  m.G = v["G"].available() ? v["G"].quantity() : m.E / (2.0 * 1.3);
  m.yield1 = v["yield1"].optional_quantity();
  m.tangent1 = v["tangent1"].optional_quantity();
  m.yield2 = v["yield2"].optional_quantity();
  m.tangent2 = v["tangent2"].optional_quantity();
  m.density = v["density"].quantity();
  if (v["allowables"].present()) {
    const Value a = v["allowables"];
    m.allowables = {a["yield"].optional_quantity(), a["ultimate"].optional_quantity(), std::nullopt,
                    a["basis"].available() ? a["basis"].text() : ""};
    if (a["elongation"].present()) m.allowables.elongation = a["elongation"].number();
    if (m.allowables.yield && m.allowables.ultimate && *m.allowables.ultimate < *m.allowables.yield)
      a["ultimate"].fail("the ultimate strength must not be below the yield strength (" +
                         sim::number_text(*m.allowables.yield / 1e6) + " MPa)");
  }
  m.rupture = v["rupture"].choice();
  if (m.rupture == "elongation" && !m.allowables.elongation)
    v["rupture"].fail("rupture at the elongation needs allowables.elongation");
  if (m.rupture == "ultimate" && !m.allowables.ultimate)
    v["rupture"].fail("rupture at the ultimate strength needs allowables.ultimate");
  if (m.yield2 && (!m.yield1 || !(*m.yield2 > *m.yield1))) v["yield2"].fail("yield2 must be above yield1");
  if (m.tangent1 && !(*m.tangent1 < m.E)) v["tangent1"].fail("the tangent modulus must be below E");
  return m;
}

SectionSpec read_section(const Value& v) {
  SectionSpec s;
  s.name = v["name"].text();
  s.shape = v["shape"].choice();
  auto need = [&v](const char* key) {
    if (!v[key].present()) v.fail("a " + v["shape"].text() + " section needs '" + key + "'");
    return v[key].quantity();
  };
  if (s.shape == "tube") {
    s.diameter = need("diameter");
    s.thickness = need("thickness");
    if (!(2 * s.thickness < s.diameter)) v["thickness"].fail("the wall is thicker than the tube's radius");
  } else if (s.shape == "round") {
    s.diameter = need("diameter");
  } else if (s.shape == "rect" || s.shape == "rect_tube") {
    s.width = need("width");
    s.depth = need("depth");
    if (s.shape == "rect_tube") s.thickness = need("thickness");
  } else {
    s.area = need("area");
    s.Iy = need("Iy");
    s.Iz = need("Iz");
    s.J = need("J");
    s.cy = need("cy");
    s.cz = need("cz");
  }
  s.local_buckling = v["local_buckling"].flag();
  if (s.local_buckling && s.shape != "tube") v["local_buckling"].fail("local buckling applies to thin-walled round tubes");
  return s;
}

std::optional<FittingSpec> read_fitting(const Value& v) {
  if (!v.present()) return std::nullopt;
  return FittingSpec{v["allowable_load"].quantity(), v["fitting_factor"].number(), v["breaks"].flag()};
}

}  // namespace

LoadAllowableSpec read_load_allowable(const Value& v) {
  return {v["allowable_load"].optional_quantity(), v["fitting_factor"].number()};
}

SeatSpec read_seat(const Value& v) {
  SeatSpec seat;
  seat.type = v["type"].choice();
  seat.name = v["name"].available() ? v["name"].text() : "";
  seat.coupling = v["coupling"].choice();
  seat.solve_start = v["solve_start"].choice();
  seat.mass_damping = v["mass_damping"].number();
  if (seat.coupling == "dynamic" && v["static_collapse"].present())
    v["coupling"].fail("a static analysis (static_collapse) has no dynamics: use quasi_static");
  if (seat.type == "rigid") {
    if (!v["places"].present()) v.fail("a rigid seat needs 'places'");
    for (const Value& p : v["places"].items()) {
      RigidPlaceSpec r;
      r.place = static_cast<int>(p["place"].integer());
      r.pan_height = p["pan_height"].quantity();
      r.pan_angle = p["pan_angle"].quantity();
      r.back_x = p["back_x"].quantity();
      r.back_angle = p["back_angle"].quantity();
      r.width = p["width"].quantity();
      r.center_y = p["center_y"].quantity();
      r.pan_depth = p["pan_depth"].quantity();
      r.back_height = p["back_height"].quantity();
      seat.places.push_back(r);
    }
    return seat;
  }
  for (const char* key : {"materials", "sections", "nodes", "elements", "supports"})
    if (!v[key].present()) v.fail(std::string("an fe seat needs '") + key + "'");
  for (const Value& m : v["materials"].items()) seat.materials.push_back(read_material(m));
  for (const Value& s : v["sections"].items()) seat.sections.push_back(read_section(s));
  std::set<int> node_ids;
  for (const Value& n : v["nodes"].items()) {
    NodeSpec node{static_cast<int>(n["id"].integer()), n["position"].vec3(), n["mass"].quantity(), n["record"].flag()};
    if (!node_ids.insert(node.id).second) n["id"].fail("duplicate node " + std::to_string(node.id));
    seat.nodes.push_back(node);
  }
  const std::string node_range = "nodes " + std::to_string(*node_ids.begin()) + ".." + std::to_string(*node_ids.rbegin());
  auto check_node = [&](const Value& at, long id) {
    if (!node_ids.count(static_cast<int>(id)))
      at.fail("no node " + std::to_string(id) + " (seat has " + node_range + ")");
    return static_cast<int>(id);
  };
  auto find_named = [](const auto& list, const std::string& name) {
    for (const auto& item : list)
      if (item.name == name) return true;
    return false;
  };
  std::set<long> absorber_elements;  // an absorber replaces its element's beam
  for (const Value& a : v["absorbers"].items()) absorber_elements.insert(a["element"].integer());
  std::set<int> element_ids;
  for (const Value& e : v["elements"].items()) {
    ElementSpec el;
    el.id = static_cast<int>(e["id"].integer());
    if (!element_ids.insert(el.id).second) e["id"].fail("duplicate element " + std::to_string(el.id));
    const std::vector<Value> ends = e["nodes"].items();
    if (ends.size() != 2) e["nodes"].fail("expected two node numbers, found " + std::to_string(ends.size()));
    el.node_i = check_node(ends[0], ends[0].integer());
    el.node_j = check_node(ends[1], ends[1].integer());
    if (el.node_i == el.node_j) e["nodes"].fail("an element needs two different nodes");
    el.section = e["section"].text();
    if (!find_named(seat.sections, el.section)) e["section"].fail("no section '" + el.section + "'");
    el.material = e["material"].text();
    if (!find_named(seat.materials, el.material)) e["material"].fail("no material '" + el.material + "'");
    el.reference_node = check_node(e["reference_node"], e["reference_node"].integer());
    el.release_i = e["release_i"].text();
    el.release_j = e["release_j"].text();
    check_codes(e["release_i"], el.release_i);
    check_codes(e["release_j"], el.release_j);
    el.elastic = e["elastic"].flag();
    el.fitting = {read_fitting(e["fitting_i"]), read_fitting(e["fitting_j"])};
    for (const char* key : {"fitting_i", "fitting_j"})
      if (e[key].present() && absorber_elements.count(el.id))
        e[key].fail("element " + std::to_string(el.id) + " is an energy absorber (seat.absorbers): it strokes by "
                    "its own law, and a fitting (with its rupture) applies to a beam");
    seat.elements.push_back(el);
  }
  for (const Value& s : v["supports"].items()) {
    SupportSpec sup;
    sup.node = check_node(s["node"], s["node"].integer());
    sup.fixed = s["fixed"].text();
    check_codes(s["fixed"], sup.fixed);
    sup.displacement = s["displacement"].vec3();
    sup.rotation = s["rotation"].vec3();
    sup.warp_duration = s["warp_duration"].quantity();
    sup.allowable = read_load_allowable(s);
    seat.supports.push_back(sup);
  }
  for (const Value& l : v["loads"].items()) {
    SeatLoadSpec load;
    load.node = check_node(l["node"], l["node"].integer());
    const bool force = l["force"].present(), moment = l["moment"].present();
    if (force == moment) l.fail("a load needs 'force' or 'moment' (one of them)");
    const std::string axis = l["direction"].choice();
    load.dof = (axis == "x" ? 0 : axis == "y" ? 1 : 2) + (moment ? 3 : 0);
    load.value = l[force ? "force" : "moment"].table(Table1D::Outside::Hold);
    seat.loads.push_back(load);
  }
  if (v["static_collapse"].present()) {
    const Value c = v["static_collapse"];
    StaticCollapseSpec sc;
    for (const Value& l : c["loads"].items()) {
      StaticCollapseSpec::Load load;
      load.node = check_node(l["node"], l["node"].integer());
      const bool force = l["force"].present(), moment = l["moment"].present();
      if (force == moment) l.fail("a load needs 'force' or 'moment' (one of them)");
      const std::string axis = l["direction"].choice();
      load.dof = (axis == "x" ? 0 : axis == "y" ? 1 : 2) + (moment ? 3 : 0);
      load.value = l[force ? "force" : "moment"].quantity();
      sc.loads.push_back(load);
    }
    if (sc.loads.empty()) c["loads"].fail("expected at least one load");
    sc.control_node = check_node(c["node"], c["node"].integer());
    const std::string axis = c["direction"].choice();
    sc.control_dof = axis == "x" ? 0 : axis == "y" ? 1 : 2;
    sc.to = c["to"].quantity();
    if (sc.to == 0.0) c["to"].fail("expected a non-zero displacement, found 0");
    double previous = sc.to;
    for (const Value& t : c["then_to"].items()) {
      sc.then_to.push_back(t.quantity());
      if (sc.then_to.back() == previous) t.fail("expected a displacement other than the previous one");
      previous = sc.then_to.back();
    }
    sc.steps = static_cast<int>(c["steps"].integer());
    seat.static_collapse = sc;
  }
  if (v["permanent_set"].present()) {
    const Value p = v["permanent_set"];
    PermanentSetSpec ps;
    for (const Value& point : p["points"].items())
      ps.points.push_back({point["name"].text(), check_node(point["node"], point["node"].integer()),
                           point["direction"].choice(), point["limit"].optional_quantity()});
    if (ps.points.empty()) p["points"].fail("expected at least one point");
    ps.unload_steps = static_cast<int>(p["unload_steps"].integer());
    seat.permanent_set = ps;
  }
  for (const Value& a : v["absorbers"].items()) {
    AbsorberSpec ab;
    ab.element = static_cast<int>(a["element"].integer());
    if (!element_ids.count(ab.element)) a["element"].fail("no element " + std::to_string(ab.element));

    ab.type = a["type"].choice();
    ab.load = a["load"].optional_quantity();
    if (a["curve"].present()) ab.curve = a["curve"].table(Table1D::Outside::Hold);
    if (ab.type == "constant" && !ab.load) a.fail("a constant absorber needs 'load'");
    if (ab.type == "tabulated" && !ab.curve) a.fail("a tabulated absorber needs 'curve'");
    ab.stiffness = a["stiffness"].optional_quantity();
    ab.max_stroke = a["max_stroke"].optional_quantity();
    if (ab.type == "tabulated" && a["stroke_hardening"].present())
      a["stroke_hardening"].fail("a tabulated absorber takes its slope while stroking from 'curve'; 'stroke_hardening' is for a constant absorber");
    ab.stroke_hardening = a["stroke_hardening"].number();
    seat.absorbers.push_back(ab);
  }
  return seat;
}

}  // namespace sim::deck
