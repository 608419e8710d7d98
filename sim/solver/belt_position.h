#pragma once
// Where an occupant's SOM-TA belt lies on it (restraint/belt_zone.h): the channels behind
// 14 CFR 25.562(c)(3) and (c)(4).
//
//   belt.<name>.lap.pelvis_margin         m, the lap belt at the midline to the nearer edge of the
//                                         pelvis zone (thighs / iliac crests); < 0 off it
//   belt.<name>.lap.pelvis_angle          rad, belt-to-pelvis angle (back and down positive)
//   belt.<name>.shoulder_<side>.shoulder_margin
//                                         m, the strap over the shoulder to the nearer of neck and tip
//
// The margins follow the belt's slide over the body from where it was worn when fitted: the
// occupant file's `fit` point of the zone (midway by default) at the fitting, then moved by the
// change of the modelled crossing since then,
//
//   along(t) = fit_along + (crossing(t) − crossing(t_fit)),   margin = min(along, L − along)
//
// because the SOM-TA belt paths do not carry where on the body a belt is worn: the lap belt
// passes the abdomino-pelvic ellipsoid at its centre section (SOM-TA 2.4.2), 5.25 in above the
// hip joints of the Part 572, and nothing but the torso ellipsoid holds a strap (no neck or
// acromion in its path), while the slide of the body under the belt is what they do model
// (docs/belts.md "Belt position"). A MADYMO segment belt has no such channels: its body points
// are fixed on the bodies, so it cannot slide by construction.
#include "sim/solver/model.h"
#include "sim/solver/state.h"

namespace sim::solver {

// The occupant's zone for belt k's lap part or its strap j (the restraint's order: left first);
// nullptr when the occupant file gives none.
const BeltZoneModel* lap_zone(const Model& m, int belt);
const BeltZoneModel* strap_zone(const Model& m, int belt, int strap);

// At the fitting of the belts (s.belt just made): the crossings the slides are measured from.
void fit_belt_positions(const Model& m, State& s);

double lap_pelvis_margin(const Model& m, const State& s, int belt);
double strap_shoulder_margin(const Model& m, const State& s, int belt, int strap);
// In the frame of the pelvis zone's segment, or of the lap belt ellipsoid's segment without one.
double lap_pelvis_angle(const Model& m, const State& s, int belt);

}  // namespace sim::solver
