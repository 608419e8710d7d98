#include "sim/criteria/criteria_mapping.h"

namespace sim {

const char* body_name(Body body) {
  switch (body) {
    case Body::Head: return "head";
    case Body::Chest: return "chest";
    case Body::Pelvis: return "pelvis";
    case Body::SeatPan: return "seat_pan";
    case Body::UpperNeck: return "upper_neck";
    case Body::Lumbar: return "lumbar";
    case Body::FemurLeft: return "femur_left";
    case Body::FemurRight: return "femur_right";
    case Body::UpperTorsoStrap: return "upper_torso_strap";
    case Body::LapBelt: return "lap_belt";
    case Body::SeatLeg: return "seat_leg";
  }
  return "?";
}

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Acceleration: return "acceleration";
    case Kind::Force: return "force";
    case Kind::Moment: return "moment";
    case Kind::Position: return "position";
  }
  return "?";
}

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::X: return "x";
    case Axis::Y: return "y";
    case Axis::Z: return "z";
    case Axis::Resultant: return "resultant";
  }
  return "?";
}

Cfc default_cfc(Body body, Kind kind, Axis /*axis*/) {
  switch (body) {
    case Body::Head: return Cfc::k1000;
    case Body::Chest: return Cfc::k180;
    case Body::Pelvis: return Cfc::k1000;
    case Body::SeatPan: return Cfc::k60;
    case Body::UpperNeck: return kind == Kind::Moment ? Cfc::k600 : Cfc::k1000;
    case Body::Lumbar: return Cfc::k600;
    case Body::FemurLeft:
    case Body::FemurRight: return Cfc::k600;
    case Body::UpperTorsoStrap:
    case Body::LapBelt: return Cfc::k60;
    case Body::SeatLeg: return Cfc::k60;
  }
  return Cfc::k60;
}

}  // namespace sim
