#include "sim/solver/criteria_roles.h"

#include "sim/core/stored_precision.h"
#include "sim/solver/belt_position.h"
#include "sim/solver/recorder.h"
#include "sim/testdata/overlay.h"
#include "sim/testdata/overlay_rating.h"
#include "sim/testdata/test_data.h"
#include "sim/testdata/test_mapping.h"

namespace sim::solver {
namespace {

const std::pair<const char*, Body> kAccelerometers[] = {{"head", Body::Head}, {"chest", Body::Chest}, {"pelvis", Body::Pelvis}};
const std::pair<const char*, Body> kLoadCells[] = {
    {"lumbar", Body::Lumbar}, {"neck", Body::UpperNeck}, {"femur_left", Body::FemurLeft}, {"femur_right", Body::FemurRight}};
const std::pair<const char*, Axis> kAxes[] = {{"x", Axis::X}, {"y", Axis::Y}, {"z", Axis::Z}};
// The 2-D occupant's spine and neck are arc beams, not load cells (SOM-TA 2.2): their axial force
// (tension positive, as a load cell's z) and bending moment (flexion positive, as its y) play
// the load cell's part.
const std::pair<const char*, Body> kArcBeams[] = {{"lumbar_spine", Body::Lumbar}, {"lumbar", Body::Lumbar}, {"neck", Body::UpperNeck}};

ChannelRole role(std::string channel, std::string occupant, Body body, Kind kind, Axis axis, std::string instance = "") {
  ChannelRole r;
  r.channel = std::move(channel);
  r.occupant = std::move(occupant);
  r.body = body;
  r.kind = kind;
  r.axis = axis;
  r.instance = std::move(instance);
  return r;
}

// A belt's margin on its zone (belt_position.h): geometric, so read unfiltered.
ChannelRole position_role(std::string channel, std::string occupant, Body body, std::string instance) {
  ChannelRole r = role(std::move(channel), std::move(occupant), body, Kind::Position, Axis::Resultant, std::move(instance));
  r.filtered = true;
  return r;
}

}  // namespace

CriteriaMapping criteria_mapping(const Model& m) {
  CriteriaMapping map;
  for (const OccupantModel& occ : m.occupants) {
    for (const AccelerometerModel& a : occ.accelerometers)
      for (const auto& [name, body] : kAccelerometers)
        if (a.channel == occ.name + "." + name) {
          for (const auto& [axis_name, axis] : kAxes)
            map.roles.push_back(role(a.channel + ".accel." + axis_name, occ.name, body, Kind::Acceleration, axis));
          map.roles.push_back(role(a.channel + ".accel.res", occ.name, body, Kind::Acceleration, Axis::Resultant));
        }
    if (occ.seat_pan)  // seat_pan.h: the DRI input
      for (const auto& [axis_name, axis] : kAxes)
        map.roles.push_back(role(occ.name + ".seat_pan.accel." + axis_name, occ.name, Body::SeatPan, Kind::Acceleration, axis));
    for (const LoadCellModel& c : occ.load_cells)
      for (const auto& [name, body] : kLoadCells)
        if (c.channel == occ.name + "." + name)
          for (const auto& [axis_name, axis] : kAxes) {
            map.roles.push_back(role(c.channel + ".force." + axis_name, occ.name, body, Kind::Force, axis));
            map.roles.push_back(role(c.channel + ".moment." + axis_name, occ.name, body, Kind::Moment, axis));
          }
    for (const JointResistanceModel& r : m.resistances) {
      if (!r.arc_beam || r.body < occ.first_body || r.body >= occ.first_body + occ.nbody) continue;
      for (const auto& [name, body] : kArcBeams)
        if (r.joint == occ.name + "." + name) {
          map.roles.push_back(role(r.joint + ".force.axial", occ.name, body, Kind::Force, Axis::Z));
          map.roles.push_back(role(r.joint + ".moment.bending", occ.name, body, Kind::Moment, Axis::Y));
        }
    }
  }
  // The head's contacts: HIC over the time the head touches something (14 CFR 25.562(c)(5)).
  for (const ContactModel& c : m.contacts) {
    const EllipsoidModel& e = m.ellipsoids[c.ellipsoid];
    if (e.region == BodyRegion::Head)
      map.roles.push_back(role(c.channel + ".force", m.occupants[e.occupant].name, Body::Head, Kind::Force, Axis::Resultant, c.name));
  }
  for (size_t k = 0; k < m.belts.size(); ++k) {
    const BeltModel& b = m.belts[k];
    const std::string occupant = m.occupants[b.occupant].name;
    map.roles.push_back(role("belt." + b.name + ".lap.force", occupant, Body::LapBelt, Kind::Force, Axis::Resultant, b.name));
    if (lap_zone(m, static_cast<int>(k)))
      map.roles.push_back(position_role("belt." + b.name + ".lap.pelvis_margin", occupant, Body::LapBelt, b.name));
    for (size_t j = 0; j < b.straps.size(); ++j) {
      const std::string strap = b.name + "." + b.straps[j];
      map.roles.push_back(role("belt." + strap + ".force", occupant, Body::UpperTorsoStrap, Kind::Force, Axis::Resultant, strap));
      if (strap_zone(m, static_cast<int>(k), static_cast<int>(j)))
        map.roles.push_back(position_role("belt." + strap + ".shoulder_margin", occupant, Body::UpperTorsoStrap, strap));
    }
  }
  return map;
}

void check_test_data(const std::vector<TestDataSpec>& specs, const std::string&, const Model& m) {
  if (specs.empty()) return;  // every build_model comes here: declare the channels only when needed
  Recording declared;
  const Recorder recorder(m, declared);  // declares every channel the run will have
  for (const TestDataSpec& spec : specs) check_test_mapping(read_test_data(spec.file.string(), spec.decimal), spec.channels, declared);
}

namespace {

// rec's time and channels as channels/*.csv keep them (stored_precision.h): the test is compared
// with what a later `seatsim report OUT --test` reads, so both give the same overlay and rating.
Recording as_stored_channels(const Recording& rec) {
  Recording stored;
  stored.time = rec.time;
  stored.channels = rec.channels;
  for (double& t : stored.time) t = as_stored(t);
  for (Channel& c : stored.channels)
    for (double& v : c.values) v = as_stored(v);
  return stored;
}

}  // namespace

void add_test_data(const std::vector<TestDataSpec>& specs, const std::string&, Recording& rec) {
  if (specs.empty()) return;
  Recording stored = as_stored_channels(rec);
  for (const TestDataSpec& spec : specs) add_test_overlays(read_test_data(spec.file.string(), spec.decimal), spec.channels, stored);
  rate_overlays(stored);
  rec.test_data = std::move(stored.test_data);
}

}  // namespace sim::solver
