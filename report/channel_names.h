#pragma once
// The channel naming convention the report relies on, in one place (docs/report.md repeats it).
// The report finds what to plot only through these names, groups and quantities, so a solver
// that names its channels this way gets every plot; anything else is still listed in the
// "Other channels" panel of its group.
//
// Pattern syntax: '*' matches any run of characters (also dots); "{occ}" (in a name or group) is
// replaced by each occupant name of SceneInfo::occupants. An empty group or quantity matches any.
#include <array>
#include <string_view>

namespace report::channels {

// The crash pulse, sled (aircraft) frame S.
inline constexpr std::string_view kSledAccelX = "sled.accel.x";        // m/s^2
inline constexpr std::string_view kSledVelocityX = "sled.velocity.x";  // m/s

// Groups with a fixed meaning.
inline constexpr std::string_view kSeatReactionsGroup = "seat_reactions";  // support reactions, N / N*m

// One time-history panel: every channel matching (group, quantity, name) goes on it.
struct Topic {
  std::string_view id;        // stable, also the SVG file stem: "head_accel" -> head_accel_center.svg
  std::string_view title;     // panel title; "{occ}" replaced
  bool per_occupant;          // one panel per occupant ({occ} in the patterns)
  std::string_view group;     // glob on Channel::group, "" any
  std::string_view quantity;  // exact Channel::quantity, "" any
  std::string_view name;      // glob on Channel::name
  bool add_resultant;         // draw |(x, y, z)| when the components .x .y .z exist and .res does not
};

// The panels in report order. Component channels end in .x/.y/.z, a resultant in .res.
inline constexpr std::array<Topic, 22> kTopics{{
    {"head_accel", "Head acceleration, {occ}", true, "", "acceleration", "{occ}.head.accel.*", true},
    {"chest_accel", "Chest acceleration, {occ}", true, "", "acceleration", "{occ}.chest.accel.*", true},
    {"pelvis_accel", "Pelvis acceleration, {occ}", true, "", "acceleration", "{occ}.pelvis.accel.*", true},
    {"seat_pan_accel", "Seat-pan acceleration (kinematic, seat axes), {occ}", true, "", "acceleration",
     "{occ}.seat_pan.accel.*", false},
    {"lumbar", "Lumbar load, {occ}", true, "", "force", "{occ}.lumbar.*", false},
    {"femur", "Femur loads, {occ}", true, "", "force", "{occ}.femur*", false},
    {"cushion", "Cushion loads, {occ}", true, "", "force", "{occ}.*cushion*", false},
    {"belts", "Belt loads", false, "", "force", "*belt*", false},
    {"springs", "Discrete spring forces", false, "springs", "force", "spring.*", false},
    {"seat_reactions", "Seat-leg reactions (forces)", false, "seat_reactions", "force", "*", false},
    {"seat_moments", "Seat-leg reactions (moments)", false, "seat_reactions", "moment", "*", false},
    {"absorber", "Energy-absorber stroke", false, "", "length", "*absorber*", false},
    {"energy", "Energy terms", false, "energy", "energy", "*", false},
    {"neck", "Upper-neck loads, {occ}", true, "", "force", "{occ}.neck.*", false},
    {"airbag_pressure", "Airbag pressure (gauge)", false, "", "stress", "airbag.*.pressure", false},
    {"airbag_volume", "Airbag volume", false, "", "volume", "airbag.*.volume", false},
    {"airbag_force", "Airbag force on the occupants", false, "", "force", "airbag.*.force", false},
    // The deck's output points (docs/solver.md, Output points), in the frame each names.
    {"point_position", "Body-point positions, {occ}", true, "{occ}_points", "length", "*", false},
    {"point_velocity", "Body-point velocities, {occ}", true, "{occ}_points", "velocity", "*", false},
    {"point_accel", "Body-point accelerations (kinematic), {occ}", true, "{occ}_points", "acceleration", "*", false},
    {"airbag_mass", "Airbag gas mass", false, "", "mass", "airbag.*.mass", false},
    {"airbag_flow", "Airbag gas inflow (inflator) and outflow (vents, fabric)", false, "", "mass flow", "airbag.*flow", false},
}};

// At most this many curves on one panel; more are split over panels "(1 of 2)".
inline constexpr int kMaxSeriesPerPanel = 8;

}  // namespace report::channels
