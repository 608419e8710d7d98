// environment.seat_in_front: the seat row ahead (SOM-TA 4.1.7; docs/seat-in-front.md).
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

// The parts of one seat back in front (sim/solver/seat_in_front.h builds their faces).
const char* const kParts[] = {"top", "upper_back", "tray_table", "lower_back", "pan_frame", "armrest_left", "armrest_right"};

bool is_part(const std::string& name) {
  for (const char* p : kParts)
    if (name == p) return true;
  return false;
}

// Every ellipsoid of every occupant, as occupant.ellipsoid.
std::vector<std::string> every_ellipsoid(const std::vector<OccupantSpec>& occupants) {
  std::vector<std::string> out;
  for (const OccupantSpec& o : occupants)
    for (const SegmentSpec& s : o.model.segments)
      for (const EllipsoidSpec& e : s.ellipsoids) out.push_back(o.name + "." + e.name);
  return out;
}

}  // namespace

SeatInFrontSpec read_seat_in_front(const Value& v, const std::vector<OccupantSpec>& occupants) {
  SeatInFrontSpec s;
  s.pitch = v["pitch"].quantity();
  s.pivot = v["pivot"].vec3();
  for (const Value& y : v["backs_y"].items()) s.backs_y.push_back(y.quantity());
  if (s.backs_y.empty()) s.backs_y.push_back(s.pivot.y());
  s.back_angle = v["back_angle"].quantity();
  s.back_height = v["back_height"].quantity();
  s.back_depth = v["back_depth"].quantity();
  s.rear_offset = v["rear_offset"].quantity();
  s.width = v["width"].quantity();
  s.tray_bottom = v["tray_bottom"].quantity();
  s.tray_top = v["tray_top"].quantity();
  if (!(s.tray_bottom < s.tray_top)) v["tray_top"].fail("expected tray_top above tray_bottom");
  if (!(s.tray_top < s.back_height)) v["tray_top"].fail("expected the tray table below the top of the back (back_height)");
  s.frame_depth = v["frame_depth"].quantity();
  s.armrest_width = v["armrest_width"].quantity();
  s.armrest_bottom = v["armrest_bottom"].quantity();
  s.armrest_top = v["armrest_top"].quantity();
  if (!(s.armrest_bottom < s.armrest_top)) v["armrest_top"].fail("expected armrest_top above armrest_bottom");
  s.law = read_law(v["law"]);
  for (const auto& [part, law] : v["laws"].entries()) {
    if (!is_part(part)) law.fail("no part '" + part + "' of a seat in front (top, upper_back, tray_table, lower_back, pan_frame, armrest_left, armrest_right)");
    s.laws[part] = read_law(law);
  }
  s.bodies = v["bodies"].present() ? expand_bodies(v["bodies"], occupants) : every_ellipsoid(occupants);
  s.break_over_moment = v["break_over_moment"].optional_quantity();
  return s;
}

}  // namespace sim::deck
