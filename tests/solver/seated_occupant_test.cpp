// The seated SOM-TA Part 572 50th (3-D) on a rigid seat with a floor: after the initial seating
// (SOM-TA 4.2) seat and floor carry the weight; left at 1 g with no pulse it stays where it was
// seated.
//
// SOM-TA's static seating *assumes* 15 % of the weight on the floor (4.2 step 2). A dynamic
// settle finds the split the statics give instead: with the thighs level, the knees at 90° and
// the feet under the knees, the settle slides the joints past their hold torque, and each foot carries
// its lower leg plus the share of the thigh that the moment balance about the hip gives,
//   F_foot = w_leg + w_thigh · d_cg / d_knee   (d from the hip along the thigh),
// 22.0 % of the weight on the floor for this occupant's masses, not 15 %.
#include <gtest/gtest.h>

#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Vector3d;

std::string deck(double pan_z, double back_x, double floor_z, double t_end) {
  return R"(title: seated 50th
occupants:
  - name: occ
    model: somta-part572-50th-3d
    position: {pelvis: [0, 0, 0.6]}
    seating: {method: settle, duration: 3.0}
seat:
  type: rigid
  places: [{place: 1, pan_height: )" + num(pan_z) + ", back_x: " + num(back_x) +
         R"(, width: 0.5, pan_depth: 0.55, back_height: 0.8}]
surfaces:
  - {name: floor, kind: floor, corners: [[-0.5, -0.6, )" + num(floor_z) + "], [1.5, -0.6, " + num(floor_z) + "], [1.5, 0.6, " +
         num(floor_z) + R"(]]}
contacts:
  - {name: pan, bodies: [occ.lower_torso, occ.hip_left, occ.hip_right, occ.thigh_left, occ.thigh_right, occ.knee_left, occ.knee_right],
     surface: seat_pan_1, law: {type: exponential, A: 200, b: 40, C0: 500}, friction: {coefficient: 0.4}}
  - {name: back, bodies: [occ.lower_torso, occ.upper_torso, occ.shoulder_left, occ.shoulder_right], surface: seat_back_1,
     law: {type: exponential, A: 200, b: 40, C0: 500}}
  - {name: floor, bodies: [occ.foot_left, occ.foot_right, occ.lower_leg_left, occ.lower_leg_right], surface: floor,
     law: {type: exponential, A: 500, b: 100, C0: 500}, friction: {coefficient: 0.5}}
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: )" + num(t_end) + R"(, integrator: rk4, dt: 1e-4}
output: {channel_interval: 1e-3, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

struct Seated {
  sim::Recording rec;
  double W = 0.0;              // N
  double floor_expected = 0.0; // N, the statics above
};

const Seated& seated() {
  static const Seated result = [] {
    // Placement from the occupant's own geometry in its reference posture (knees at 90°): the
    // pan touches the lowest of the pelvis and thigh surfaces, the floor the lowest foot, the
    // back is 5 mm behind the torso.
    std::string probe_text = deck(-1.0, -1.0, -2.0, 1e-3);
    probe_text.replace(probe_text.find("method: settle, duration: 3.0"), 29, "method: none");
    probe_text.replace(probe_text.find("print_interval: 0.01"), 20, "print_interval: 0.001");
    const sim::Recording probe = run_deck_text("seated_probe", probe_text);
    const sim::Snapshot& s0 = probe.snapshots.front();
    const double pan_z = lowest_z(s0, [](const std::string& n) {
      return n == "lower_torso" || n.rfind("hip", 0) == 0 || n.rfind("thigh", 0) == 0;
    });
    const double floor_z = lowest_z(s0, [](const std::string& n) { return n.rfind("foot", 0) == 0; });
    double back_x = 1e300;
    for (const sim::SnapEllipsoid& e : s0.ellipsoids)
      if (e.name == "lower_torso" || e.name == "upper_torso") back_x = std::min(back_x, -extent(e, Vector3d(-1, 0, 0)));
    const fs::path file = write_text(fresh_dir("seated") / "seated.yaml", deck(pan_z, back_x - 0.005, floor_z, 0.2));
    const sim::DeckSpec spec = sim::load_deck(file);
    Seated out;
    const sim::OccupantModelSpec& m = spec.occupants[0].model;
    out.W = m.total_mass() * spec.gravity;
    for (const char* side : {"left", "right"}) {
      const sim::SegmentSpec& thigh = m.segments[m.find_segment(std::string("thigh_") + side)];
      const sim::SegmentSpec& leg = m.segments[m.find_segment(std::string("lower_leg_") + side)];
      const double d_cg = std::abs(thigh.joint->p_BJ.x());             // hip to thigh CG
      const double d_knee = d_cg + leg.joint->p_PJ.x();                // hip to knee
      out.floor_expected += (leg.mass + thigh.mass * d_cg / d_knee) * spec.gravity;
    }
    out.rec = sim::solver::simulate(sim::solver::build_model(spec));
    return out;
  }();
  return result;
}

TEST(SeatedOccupant, SeatAndFloorCarryTheWeightAsTheStaticsSay) {
  const Seated& s = seated();
  ASSERT_FALSE(s.rec.facts.diverged) << s.rec.facts.divergence_message;
  double pan = 0.0, floor = 0.0, back = 0.0;
  for (const auto& [name, force] : s.rec.facts.initial_loads) {
    if (name.find("seat_pan_1") != std::string::npos) pan += force;
    else if (name.find("floor") != std::string::npos) floor += force;
    else if (name.find("seat_back_1") != std::string::npos) back += force;
  }
  const double W = s.W;
  std::cout << "initial loads: seat pan " << pan << " N (" << 100 * pan / W << " %), floor " << floor << " N ("
            << 100 * floor / W << " %; statics " << 100 * s.floor_expected / W << " %), back " << back
            << " N, weight " << W << " N; " << s.rec.facts.pulse.at("seating") << ", residual speed "
            << s.rec.facts.pulse.at("seating_residual_speed") << "\n";
  // Vertical equilibrium: pan and floor are level and the back vertical and frictionless, so
  // their normal forces carry the weight. What the seating's extra damping still carries at
  // its residual speed (c·v ≈ 5e3 N·s/m · 4 mm/s ≈ 20 N spread over the DOFs) is ~0.5 %.
  EXPECT_NEAR(pan + floor, W, 0.01 * W);
  // The floor's share against the statics (22.0 %): the hip friction (M_D ≈ 34 N·m, regularised
  // over 0.01 rad/s) still holding 2 N·m per hip would shift it by 1.5 % of W.
  EXPECT_NEAR(floor, s.floor_expected, 0.015 * W);
  EXPECT_GT(pan, 0.7 * W);  // most of the weight is on the seat
}

TEST(SeatedOccupant, DoesNotDriftAtOneGWithoutAPulse) {
  const Seated& s = seated();
  ASSERT_FALSE(s.rec.facts.diverged) << s.rec.facts.divergence_message;
  // After seating every segment moved at a few mm/s, which over 0.2 s is under 1 mm; the joint
  // friction (somta_dummy M_D) holds the posture. 3 mm allows for the release of the seating
  // damping, and is far below what an unbalanced force of 1 % of W would give
  // (½·0.1 g·(0.2 s)² = 20 mm).
  for (const char* axis : {"x", "y", "z"}) {
    const sim::Channel& p = channel(s.rec, std::string("occ.pelvis.position.") + axis);
    double moved = 0.0;
    for (double v : p.values) moved = std::max(moved, std::abs(v - p.values.front()));
    std::cout << "pelvis drift in " << axis << ": " << moved * 1e3 << " mm\n";
    EXPECT_LT(moved, 0.003) << "pelvis drift in " << axis;
  }
}

TEST(SeatedOccupant, SeatingReachesItsResidualSpeed) {
  const Seated& s = seated();
  const std::string text = s.rec.facts.pulse.at("seating_residual_speed");  // "X m/s"
  const double residual = std::stod(text);
  EXPECT_LT(residual, 0.002) << text;
}

}  // namespace
