// Mirror symmetry: the Hybrid III 50th at y = 0 on a symmetric rigid seat with a symmetric lap
// belt, under an x-z pulse, stays symmetric about the x-z plane: left and right segments mirror
// each other and the segments on the plane stay on it.
#include <gtest/gtest.h>

#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Vector3d;

std::string mirror_name(std::string n) {
  if (auto i = n.find("left"); i != std::string::npos) return n.replace(i, 4, "right");
  if (auto i = n.find("right"); i != std::string::npos) return n.replace(i, 5, "left");
  return n;
}

// The SOM-TA Part 572 occupant is mirror-symmetric by construction. The MADYMO Hybrid III database
// is too, but for its head's inertia axes (hybrid3_mirror_test.cpp): see Hybrid3... below.
std::string deck(double pan_z, double back_x, double floor_z, double t_end, const std::string& model = "somta-part572-50th-3d") {
  const std::string pan = std::to_string(pan_z), back = std::to_string(back_x), floor = std::to_string(floor_z);
  return R"(title: symmetry
occupants:
  - name: occ
    model: )" + model + R"(
    position: {pelvis: [0, 0, 0.5]}
    seating: {method: none}
seat:
  type: rigid
  places: [{place: 1, pan_height: )" + pan + ", back_x: " + back + R"(, width: 0.6, center_y: 0, pan_depth: 0.6, back_height: 0.9}]
surfaces:
  - {name: floor, kind: floor, corners: [[-0.5, -0.6, )" + floor + "], [1.5, -0.6, " + floor + "], [1.5, 0.6, " + floor + R"(]]}
contacts:
  - {bodies: [occ.*], surface: seat_pan_1, law: {type: exponential, A: 200, b: 40, C0: 500}, friction: {coefficient: 0.3}}
  - {bodies: [occ.*], surface: seat_back_1, law: {type: exponential, A: 200, b: 40, C0: 500}}
  - {bodies: [occ.*], surface: floor, law: {type: linear, stiffness: 2e5, damping: 2000}, friction: {coefficient: 0.5}}
belts:
  - name: lap
    occupant: occ
    type: lap
    anchors: {lap_left: {position: [-0.1, 0.25, 0.3]}, lap_right: {position: [-0.1, -0.25, 0.3]}}
    webbing: {loading: [[0, 0], [0.04, 2450], [0.10, 5780], [0.16, 10000]]}
pulse:
  attitude: {pitch: -10}
  initial_velocity: [13, 0, 0]
  acceleration:
    x: {x: [0, 0.05, 0.1], y: [0, -157, 0]}
    z: {x: [0, 0.04, 0.08], y: [0, 60, 0]}
solver: {t_end: )" + std::to_string(t_end) + R"(, integrator: rk4, dt: 1e-4}
output: {channel_interval: 1e-3, print_interval: )" + std::string(t_end < 0.01 ? "0.001" : "0.01") + R"(, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

// Runs the symmetric seat, belt and pulse with occupant `model` placed on the seat; returns the
// largest mirror mismatch of the mass centres over the run [m].
// With `symmetric`, the accelerometers on the plane must also read no lateral acceleration.
double largest_mirror_mismatch(const std::string& name, const std::string& model, bool symmetric = true) {
  // Where the occupant is: its seat goes 5 mm into the lowest ellipsoid of the pelvis, the floor
  // under the feet, the back behind the torso.
  const sim::Recording probe = run_deck_text(name + "_probe", deck(0.0, -1.0, -1.0, 1e-3, model));
  const sim::Snapshot& s0 = probe.snapshots.front();
  const auto has = [](const char* part) { return [part](const std::string& n) { return n.find(part) != std::string::npos; }; };
  const double pan_z = lowest_z(s0, [](const std::string& n) { return n == "lower_torso" || n.rfind("upper_leg", 0) == 0; }) + 0.005;
  const double floor_z = std::min(lowest_z(s0, has("foot")), lowest_z(s0, has("heel"))) + 0.003;
  double back_x = 1e300;
  for (const sim::SnapEllipsoid& e : s0.ellipsoids)
    if (e.name.find("torso") != std::string::npos) back_x = std::min(back_x, -extent(e, Vector3d(-1, 0, 0)));
  const sim::Recording rec = run_deck_text(name, deck(pan_z, back_x - 0.01, floor_z, 0.2, model));
  EXPECT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  EXPECT_GT(max_abs(channel(rec, "belt.lap.lap.force")), 1000.0);  // the belt takes the pulse
  EXPECT_GE(rec.snapshots.size(), 20u);
  int pairs = 0;
  double worst = 0.0, travel = 0.0;
  for (const sim::Snapshot& s : rec.snapshots) {
    for (const sim::SnapBody& b : s.bodies) {
      const Vector3d p = in_sled(s, b.p_WBcm);
      travel = std::max(travel, (p - in_sled(rec.snapshots[0], body(rec.snapshots[0], b.name).p_WBcm)).norm());
      const std::string m = mirror_name(b.name);
      const Vector3d q = in_sled(s, body(s, m).p_WBcm);
      worst = std::max(worst, (p - Vector3d(q.x(), -q.y(), q.z())).norm());
      if (m != b.name) ++pairs;
    }
  }
  EXPECT_GT(pairs, 0);
  EXPECT_GT(travel, 0.05);  // the occupant really moves in the sled
  // Accelerometers on the plane of symmetry read no lateral acceleration.
  for (const char* a : {"occ.head.accel.y", "occ.chest.accel.y", "occ.pelvis.accel.y"})
    if (const sim::Channel* c = rec.find(a); c && symmetric) {
      EXPECT_LT(max_abs(*c), 1e-6) << a;  // against peaks of ~100 m/s² in x and z
    }
  std::cout << model << ": largest mirror mismatch " << worst << " m\n";
  return worst;
}

// Round-off of a symmetric computation done in an asymmetric order (left before right) grows
// slowly in a damped impact; 1e-9 m is the issue's bound and a thousandth of a micrometre: an
// asymmetric force of 1e-6 N would already exceed it.
constexpr double kMirrorBound = 1e-9;

TEST(Symmetry, SymmetricOccupantUnderSymmetricPulseStaysSymmetric) {
  EXPECT_LT(largest_mirror_mismatch("symmetry", "somta-part572-50th-3d"), kMirrorBound);
}

// The Hybrid III 50th's only asymmetry is its head's printed inertia cosine matrix (4 decimals,
// with 1e-4..6e-4 in the entries that couple y to x and z; hybrid3_mirror_test.cpp finds it and
// nothing else). With that matrix made exactly symmetric (the y axis kept, the x-z rotation of
// the printed entries: atan2(0.4475, 0.8943)) the dummy stays symmetric to round-off; as printed,
// the products of inertia (~4e-6 kg·m²) push it off the plane measurably.
TEST(Symmetry, Hybrid3SymmetrisedHeadStaysSymmetric) {
  const fs::path dir = fresh_dir("hybrid3_symmetric_model");  // not a run's folder: run_deck_text empties those
  std::string text = read_text(fs::path(SEATSIM_SOURCE_DIR) / "data" / "occupants" / "hybrid3-50th.yaml");
  const std::string printed = "matrix: [[0.8943, 0.0002, 0.4475], [-0.0001, -1.0000, 0.0006], [0.4475, -0.0006, -0.8943]]";
  const size_t at = text.find(printed);
  ASSERT_NE(at, std::string::npos) << "the head's inertia_frame changed in data/occupants/hybrid3-50th.yaml";
  const double a = std::atan2(0.4475, 0.8943), c = std::cos(a), s = std::sin(a);
  text.replace(at, printed.size(), "matrix: [[" + num(c) + ", 0, " + num(s) + "], [0, -1, 0], [" + num(s) + ", 0, " + num(-c) + "]]");
  const fs::path file = write_text(dir / "hybrid3-50th-symmetric.yaml", text);
  EXPECT_LT(largest_mirror_mismatch("hybrid3_symmetric", file.string()), kMirrorBound);
  EXPECT_GT(largest_mirror_mismatch("hybrid3_printed", "hybrid3-50th", false), 10 * kMirrorBound);  // the diagnosis (1.4e-6 m measured)
}

}  // namespace
