#pragma once
// Which channel of a Recording (or of test data) is which: occupant, body region, kind of
// measurement and axis. The deck (or the test-data reader) fills a CriteriaMapping; the criteria
// evaluation reads only this.
//
// Signs are SAE J211's: forces along the load cell axis positive in tension (lumbar, femur and
// neck Fz: compression negative), neck My positive in flexion, belt loads positive in tension,
// accelerations along the segment axes. `sign` turns a channel with the opposite convention round.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/criteria/cfc_filter.h"
#include "sim/criteria/nij.h"

namespace sim {

enum class Body {
  Head,             // head CG acceleration; its Force roles: the head's contact forces
  Chest,            // chest (upper torso) CG acceleration
  Pelvis,           // pelvis acceleration
  SeatPan,          // seat-pan acceleration (DRI input, z along the spine)
  UpperNeck,        // upper neck load cell forces and moments
  Lumbar,           // lumbar load cell (pelvis to lumbar column)
  FemurLeft,        // left femur load cell
  FemurRight,       // right femur load cell
  UpperTorsoStrap,  // shoulder belt / harness strap load
  LapBelt,          // lap belt load
  SeatLeg,          // seat-leg / floor-fitting reaction
};

// Position: where a belt lies on the body, as its margin to the nearer edge of the zone it must
// stay in (m, < 0 off it; restraint/belt_zone.h). Geometric: never filtered.
enum class Kind { Acceleration, Force, Moment, Position };
enum class Axis { X, Y, Z, Resultant };

const char* body_name(Body body);  // "head", "upper_neck", "femur_left", ...
const char* kind_name(Kind kind);  // "acceleration", "force", "moment", "position"
const char* axis_name(Axis axis);  // "x", "y", "z", "resultant"

struct ChannelRole {
  std::string channel;     // Channel::name (or test-data channel name)
  std::string occupant;    // "center"; empty for a seat channel (seat legs)
  Body body = Body::Head;
  Kind kind = Kind::Acceleration;
  Axis axis = Axis::X;
  std::string instance;    // tells several straps or seat legs apart: "left", "front_inboard"; may be empty
  std::optional<Cfc> cfc;  // the class to filter at; unset: default_cfc(body, kind, axis)
  bool filtered = false;   // the values are already filtered: use them as they are
  double sign = 1.0;       // values × sign are in SAE J211 signs
};

struct CriteriaMapping {
  std::vector<ChannelRole> roles;
  std::map<std::string, DummySize> dummies;  // occupant -> dummy for Nij; default: the regulation's
};

// The SAE J211-1 Appendix A class for a measurement (docs/criteria.md gives the table):
// head acceleration 1000, chest and pelvis acceleration 180/1000, seat pan 60, neck forces 1000,
// neck moments 600, lumbar forces and moments 600 (AC 25.562-1B), femur 600, belts 60, seat legs 60.
Cfc default_cfc(Body body, Kind kind, Axis axis);

}  // namespace sim
