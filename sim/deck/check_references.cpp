// Cross-section checks: unique names, and every name that points elsewhere finds its target.
#include <algorithm>
#include <set>

#include "sim/criteria/cfc_filter.h"
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

template <typename List>
void check_unique(const Value& list, const List& items, const char* what) {
  std::set<std::string> seen;
  const std::vector<Value> values = list.items();
  for (size_t i = 0; i < items.size(); ++i)
    if (!seen.insert(items[i].name).second) values[i]["name"].fail(std::string("duplicate ") + what + " name '" + items[i].name + "'");
}

void check_attachment(const Value& at, const std::string& attached_to, const SeatSpec& seat, bool nodes_allowed = true) {
  if (attached_to == "sled" || attached_to == "ground") return;
  if (nodes_allowed && attached_to.rfind("node:", 0) == 0) {
    if (seat.type != "fe") at.fail("'" + attached_to + "' needs an fe seat");
    const std::string id = attached_to.substr(5);
    for (const NodeSpec& n : seat.nodes)
      if (std::to_string(n.id) == id) return;
    at.fail("no seat node " + id);
  }
  at.fail(std::string("expected sled, ground") + (nodes_allowed ? " or node:<id>" : " (use seat_nodes for a surface on the seat)") +
          ", found '" + attached_to + "'");
}

}  // namespace

void check_references(const Value& deck, const DeckSpec& spec) {
  if (spec.occupants.size() > 3) deck["occupants"].fail("at most 3 occupants, found " + std::to_string(spec.occupants.size()));
  check_unique(deck["occupants"], spec.occupants, "occupant");
  check_unique(deck["surfaces"], spec.surfaces, "surface");
  check_unique(deck["belts"], spec.belts, "belt");
  check_unique(deck["airbags"], spec.airbags, "airbag");
  check_unique(deck["springs"], spec.springs, "spring");
  check_unique(deck["wsu_airbags"], spec.wsu_airbags, "airbag");
  for (size_t i = 0; i < spec.wsu_airbags.size(); ++i)  // one channel group airbag.<name>.* per bag
    for (const AirbagSpec& a : spec.airbags)
      if (a.name == spec.wsu_airbags[i].name)
        deck["wsu_airbags"].items()[i]["name"].fail("airbag name '" + a.name + "' is also in airbags");
  if (!spec.pulse.standard && spec.pulse.acceleration.empty() && spec.pulse.v0_S.norm() == 0.0 &&
      spec.pulse.attitude_rate0.norm() == 0.0 && spec.occupants.empty() && spec.seat.type.empty())
    deck["pulse"].fail("nothing to simulate: no occupant, no seat and no motion");
  if (spec.seat.static_collapse) {
    const Value at = deck["seat"]["static_collapse"];
    if (spec.seat.type != "fe") at.fail("a static analysis needs an fe seat, found type '" + spec.seat.type + "'");
    if (!spec.occupants.empty()) at.fail("a static analysis loads the seat alone; the deck has occupants (remove them or the analysis)");
  }

  const std::vector<Value> occupants = deck["occupants"].items();
  // An output point's filter needs a sample rate its class allows (J211: 1/T > 4.24 CFC).
  for (size_t i = 0; i < spec.occupants.size(); ++i) {
    const std::vector<Value> points = occupants[i]["output_points"].items();
    for (size_t k = 0; k < points.size(); ++k) {
      const int cfc = spec.occupants[i].output_points[k].cfc;
      if (cfc == 0) continue;
      try {
        (void)cfc_coefficients(cfc_from_class(cfc), spec.output.channel_interval);
      } catch (const std::invalid_argument& e) {
        points[k]["cfc"].fail(std::string(e.what()) + " (output.channel_interval)");
      }
    }
  }
  for (size_t i = 0; i < spec.occupants.size(); ++i) {
    const std::optional<int> node = spec.occupants[i].seat_pan_node;
    if (!node) continue;
    const Value at = occupants[i]["seat_pan_node"];
    if (spec.seat.type != "fe")
      at.fail("a seat-pan node needs an fe seat (a rigid seat's pan is the sled), found " +
              (spec.seat.type.empty() ? std::string("no seat") : "a " + spec.seat.type + " seat"));
    if (std::none_of(spec.seat.nodes.begin(), spec.seat.nodes.end(), [&](const NodeSpec& n) { return n.id == *node; }))
      at.fail("no seat node " + std::to_string(*node));
  }

  const std::vector<Value> surfaces = deck["surfaces"].items();
  for (size_t i = 0; i < spec.surfaces.size(); ++i) {
    check_attachment(surfaces[i]["attached_to"], spec.surfaces[i].attached_to, spec.seat, false);
    if (!spec.surfaces[i].seat_nodes.empty()) {
      if (spec.seat.type != "fe") surfaces[i]["seat_nodes"].fail("seat_nodes need an fe seat");
      const std::vector<Value> ids = surfaces[i]["seat_nodes"].items();
      for (size_t k = 0; k < ids.size(); ++k) {
        bool found = false;
        for (const NodeSpec& n : spec.seat.nodes) found |= n.id == spec.surfaces[i].seat_nodes[k];
        if (!found) ids[k].fail("no seat node " + std::to_string(spec.surfaces[i].seat_nodes[k]));
      }
    }
  }

  const std::vector<Value> contacts = deck["contacts"].items();
  for (size_t i = 0; i < spec.contacts.size(); ++i) {
    const ContactSpec& c = spec.contacts[i];
    if (c.surface.empty()) continue;
    bool found = false;
    std::string known;
    auto consider = [&](const std::string& name) {
      found |= name == c.surface;
      known += (known.empty() ? "" : ", ") + name;
    };
    for (const SurfaceSpec& s : spec.surfaces) consider(s.name);
    // A rigid seat provides seat_pan_<place> and seat_back_<place>.
    for (const RigidPlaceSpec& p : spec.seat.places) {
      consider("seat_pan_" + std::to_string(p.place));
      consider("seat_back_" + std::to_string(p.place));
    }
    if (!found) contacts[i]["surface"].fail("no surface '" + c.surface + "' (surfaces: " + (known.empty() ? "none" : known) + ")");
  }

  const std::vector<Value> belts = deck["belts"].items();
  for (size_t i = 0; i < spec.belts.size(); ++i) {
    const BeltSpec& b = spec.belts[i];
    bool found = false;
    for (const OccupantSpec& o : spec.occupants) found |= o.name == b.occupant;
    if (!found) belts[i]["occupant"].fail("no occupant '" + b.occupant + "'");
    for (const auto& [name, anchor] : b.anchors) check_attachment(belts[i]["anchors"], anchor.attached_to, spec.seat);
  }

  const std::vector<Value> airbags = deck["airbags"].items();
  for (size_t i = 0; i < spec.airbags.size(); ++i) {
    const std::string& to = spec.airbags[i].attached_to;
    if (to.rfind("belt:", 0) != 0) continue;
    const std::string belt = to.substr(5);
    std::string known;
    bool found = false;
    for (const BeltSpec& b : spec.belts) {  // a multi belt has no lap line
      if (b.type == "multi") continue;
      found |= b.name == belt;
      known += (known.empty() ? "" : ", ") + b.name;
    }
    if (!found) airbags[i]["attached_to"].fail("no belt '" + belt + "' (belts: " + (known.empty() ? "none" : known) + ")");
  }

  std::set<int> places;
  for (size_t i = 0; i < spec.occupants.size(); ++i)
    if (!places.insert(spec.occupants[i].place).second)
      deck["occupants"].items()[i]["place"].fail("two occupants in place " + std::to_string(spec.occupants[i].place));
}

}  // namespace sim::deck
