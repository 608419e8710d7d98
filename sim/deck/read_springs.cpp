// springs[i]: discrete nonlinear springs between body points and the sled (docs/springs.md).
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

// "sled", or "<occupant>.<segment>" naming a segment of a deck occupant.
SpringEndSpec read_spring_end(const Value& v, const std::vector<OccupantSpec>& occupants) {
  SpringEndSpec end;
  end.body = v["body"].text();
  end.point = v["point"].vec3();
  if (end.body == "sled") return end;
  const size_t dot = end.body.find('.');
  const std::string occupant = end.body.substr(0, dot);
  for (const OccupantSpec& o : occupants)
    if (o.name == occupant) {
      if (dot != std::string::npos && o.model.find_segment(end.body.substr(dot + 1)) >= 0) return end;
      std::string known;
      for (const SegmentSpec& s : o.model.segments) known += (known.empty() ? "" : ", ") + s.name;
      v["body"].fail("occupant '" + occupant + "' has no segment '" + (dot == std::string::npos ? "" : end.body.substr(dot + 1)) +
                     "' (segments: " + known + ")");
    }
  v["body"].fail("expected sled or <occupant>.<segment>, found '" + end.body + "'");
}

}  // namespace

SpringSpec read_spring(const Value& v, const std::vector<OccupantSpec>& occupants) {
  SpringSpec s;
  s.name = v["name"].text();
  const std::vector<Value> ends = v["ends"].items();
  if (ends.size() != 2) v["ends"].fail("expected 2 ends, found " + std::to_string(ends.size()));
  for (int k = 0; k < 2; ++k) s.ends[k] = read_spring_end(ends[k], occupants);
  if (s.ends[0].body == "sled" && s.ends[1].body == "sled") v["ends"].fail("both ends are on the sled: the spring would act on nothing");
  s.compression = v["acts_in"].choice() == "compression";
  s.loading = v["loading"].table(Table1D::Outside::Linear);
  if (v["unloading"].present()) s.unloading = v["unloading"].table(Table1D::Outside::Linear);
  s.hysteresis_slope = v["hysteresis_slope"].optional_quantity().value_or(0.0);
  if (s.unloading && s.hysteresis_slope == 0.0) v["unloading"].fail("an unloading table needs a hysteresis_slope (the slope between the two tables)");
  s.elastic_limit = v["elastic_limit"].quantity();
  s.damping = v["damping"].quantity();
  s.free_length = v["free_length"].optional_quantity();
  return s;
}

}  // namespace sim::deck
