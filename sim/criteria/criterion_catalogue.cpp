#include "sim/criteria/criterion_catalogue.h"

#include <utility>

namespace sim {

namespace {
constexpr std::string_view kFrictionlessSlide =
    "the belt slides over a frictionless body, at least as far as a real belt would, so a margin below 0 "
    "does not show that it left its zone (docs/belts.md \"Belt position\")";
}  // namespace

const std::vector<CriterionInfo>& criterion_catalogue() {
  using Q = Quantity;
  static const std::vector<CriterionInfo> all = {
      {"hic", "HIC over the whole record", Body::Head, {Kind::Acceleration}, "1", Q::Dimensionless},
      {"hic15", "HIC, 15 ms window", Body::Head, {Kind::Acceleration}, "1", Q::Dimensionless},
      {"hic36", "HIC, 36 ms window", Body::Head, {Kind::Acceleration}, "1", Q::Dimensionless},
      {"head_si", "Gadd severity index of the head", Body::Head, {Kind::Acceleration}, "1", Q::Dimensionless},
      {"head_peak", "peak resultant head acceleration", Body::Head, {Kind::Acceleration}, "m/s^2", Q::Acceleration},
      {"chest_a3ms", "resultant chest acceleration exceeded for 3 ms", Body::Chest, {Kind::Acceleration}, "m/s^2",
       Q::Acceleration},
      {"chest_si", "Gadd severity index of the chest", Body::Chest, {Kind::Acceleration}, "1", Q::Dimensionless},
      {"pelvis_accel_z", "peak pelvis acceleration along its z axis (the spine), as its accelerometer reads it, CFC 60",
       Body::Pelvis, {Kind::Acceleration}, "m/s^2", Q::Acceleration},
      {"dri", "dynamic response index of the seat-pan acceleration along z", Body::SeatPan, {Kind::Acceleration}, "1",
       Q::Dimensionless},
      {"seat_pan_accel_z", "peak seat-pan acceleration along the seat's z axis (kinematic), CFC 60", Body::SeatPan,
       {Kind::Acceleration}, "m/s^2", Q::Acceleration},
      {"lumbar_load", "peak compression of the lumbar load cell", Body::Lumbar, {Kind::Force}, "N", Q::Force},
      {"lumbar_tension", "peak tension of the lumbar load cell", Body::Lumbar, {Kind::Force}, "N", Q::Force},
      {"femur_left", "peak compression of the left femur", Body::FemurLeft, {Kind::Force}, "N", Q::Force},
      {"femur_right", "peak compression of the right femur", Body::FemurRight, {Kind::Force}, "N", Q::Force},
      {"neck_tension", "peak upper neck tension", Body::UpperNeck, {Kind::Force}, "N", Q::Force},
      {"neck_compression", "peak upper neck compression", Body::UpperNeck, {Kind::Force}, "N", Q::Force},
      {"neck_flexion", "peak upper neck flexion moment", Body::UpperNeck, {Kind::Moment}, "N*m", Q::Moment},
      {"neck_extension", "peak upper neck extension moment", Body::UpperNeck, {Kind::Moment}, "N*m", Q::Moment},
      {"nij", "Nij, the largest of its four quadrants", Body::UpperNeck, {Kind::Force, Kind::Moment}, "1",
       Q::Dimensionless},
      {"nij_nte", "Nij, tension-extension", Body::UpperNeck, {Kind::Force, Kind::Moment}, "1", Q::Dimensionless},
      {"nij_ntf", "Nij, tension-flexion", Body::UpperNeck, {Kind::Force, Kind::Moment}, "1", Q::Dimensionless},
      {"nij_nce", "Nij, compression-extension", Body::UpperNeck, {Kind::Force, Kind::Moment}, "1", Q::Dimensionless},
      {"nij_ncf", "Nij, compression-flexion", Body::UpperNeck, {Kind::Force, Kind::Moment}, "1", Q::Dimensionless},
      {"upper_torso_strap", "peak tension of a single upper torso strap", Body::UpperTorsoStrap, {Kind::Force}, "N",
       Q::Force},
      {"upper_torso_strap_total", "peak total tension of two or more upper torso straps", Body::UpperTorsoStrap,
       {Kind::Force}, "N", Q::Force},
      {"lap_belt", "peak lap belt tension (one lap belt)", Body::LapBelt, {Kind::Force}, "N", Q::Force},
      {"upper_torso_strap_on_shoulder",
       "least margin of the upper torso straps to the neck or the shoulder tip over the event (< 0: off the shoulder)",
       Body::UpperTorsoStrap, {Kind::Position}, "m", Q::Length, false, false, kFrictionlessSlide},
      {"lap_belt_on_pelvis",
       "least margin of the lap belt to the thighs or the iliac crests over the event (< 0: off the pelvis)",
       Body::LapBelt, {Kind::Position}, "m", Q::Length, false, false, kFrictionlessSlide},
      {"seat_leg", "peak resultant seat-leg reaction (one leg)", Body::SeatLeg, {Kind::Force}, "N", Q::Force, true, true},
  };
  return all;
}

const CriterionInfo* find_criterion(std::string_view id) {
  for (const CriterionInfo& c : criterion_catalogue())
    if (c.id == id) return &c;
  return nullptr;
}

std::string role_text(const CriterionInfo& info) {
  if (info.body == Body::UpperNeck)  // one cell, read for its force, its moment or both
    return info.kinds.size() > 1 ? "upper neck load cell (force and moment)"
           : info.kinds[0] == Kind::Moment ? "upper neck load cell moment" : "upper neck load cell force";
  if (info.kinds[0] == Kind::Position)
    return info.body == Body::LapBelt ? "lap belt position on the pelvis (the occupant file's belt_zones.pelvis)"
                                      : "upper torso strap position on the shoulder (the occupant file's belt_zones.shoulder)";
  static const std::pair<Body, const char*> kNames[] = {
      {Body::Head, "head accelerometer"},        {Body::Chest, "chest accelerometer"},
      {Body::Pelvis, "pelvis accelerometer"},    {Body::SeatPan, "seat-pan accelerometer"},
      {Body::Lumbar, "lumbar load cell"},        {Body::FemurLeft, "left femur load cell"},
      {Body::FemurRight, "right femur load cell"}, {Body::UpperTorsoStrap, "upper torso strap"},
      {Body::LapBelt, "lap belt"},               {Body::SeatLeg, "seat-leg load cell"}};
  for (const auto& [body, name] : kNames)
    if (body == info.body) return name;
  return "?";
}

}  // namespace sim
