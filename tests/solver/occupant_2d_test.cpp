// The SOM-TA 2-D occupant end to end (tests/data/solver/somta2d_vertical.yaml): planar root,
// arc-beam lumbar spine and neck (SOM-TA 2.2), seated on a rigid seat, then a +Gz sled pulse.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "sim/multibody/energy.h"
#include "sim/solver/criteria_roles.h"
#include "sim/solver/dynamics.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Vector3d;

// A segment's absolute angle θ about +Y (SOM-TA Appendix B), from its rotation R_y(θ).
double theta(const sim::SnapBody& b) { return std::atan2(b.R_WB(0, 2), b.R_WB(0, 0)); }

// The static axial force of an arc beam carrying weight W above it (tension positive): by virtual
// work on the arc length s, −W times the vertical rate of the arc's end, ∂z/∂s = sinc(φ/2)·cos θc,
// θc = θ1 + φ/2 the chord's angle (SOM-TA eq. 22).
double static_axial_force(double W, double theta1, double theta2) {
  const double phi = theta2 - theta1, half = 0.5 * phi;
  const double sinc = std::abs(half) < 1e-8 ? 1.0 : std::sin(half) / half;
  return -W * sinc * std::cos(theta1 + half);
}

struct VerticalRun {
  sim::solver::Model model;
  sim::Recording rec;
};

VerticalRun run_vertical() {
  const fs::path deck = fs::path(SEATSIM_TEST_DATA_DIR) / "solver" / "somta2d_vertical.yaml";
  VerticalRun r{sim::solver::build_model(sim::load_deck(deck)), {}};
  r.rec = sim::solver::simulate(r.model);
  return r;
}

TEST(Occupant2D, SeatedUnderVerticalPulse) {
  const VerticalRun r = run_vertical();
  const sim::Recording& rec = r.rec;
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  ASSERT_NEAR(rec.time.back(), 0.15, 1e-9);  // completes
  const sim::Channel& lumbar = channel(rec, "occ.lumbar_spine.force.axial");
  const sim::Channel& lumbar_m = channel(rec, "occ.lumbar_spine.moment.bending");
  const sim::Channel& neck = channel(rec, "occ.neck.force.axial");
  EXPECT_EQ(lumbar.unit, "N");
  EXPECT_EQ(lumbar_m.unit, "N*m");

  // Statics at t = 0 (settled, free of the seat back, nothing touching the upper body): each beam
  // carries the weight above it. The tolerance, 1 % (3 N of 300 N for the lumbar spine), covers
  // what "at rest" leaves: the settling stops at a residual speed of 0.5 mm/s, against which the
  // spine's C0 = 875 N·s/m adds < 0.5 N and the residual accelerations (~ω·v for the 2 Hz settling
  // mode, 6e-3 m/s² on 30 kg) < 0.2 N; the rest of the budget is margin.
  const sim::mb::Tree& tree = r.model.tree;
  const double g = tree.gravity_W.norm();
  const double W_lumbar = g * sim::mb::subtree_mass(tree, tree.body("occ.upper_torso"));
  const double W_neck = g * sim::mb::subtree_mass(tree, tree.body("occ.head"));
  // Upper torso, head and arms: 67.35 lbf in the file, whose masses are weights over SOM-TA's g = 386 in/s².
  ASSERT_NEAR(W_lumbar, 67.35 * sim::kPoundForce * g / sim::kEnglishGravity, 1e-9);
  ASSERT_FALSE(rec.snapshots.empty());
  const sim::Snapshot& s0 = rec.snapshots.front();
  ASSERT_NEAR(s0.time, 0.0, 1e-12);
  ASSERT_NEAR(rec.time.front(), 0.0, 1e-12);
  const double t1 = theta(body(s0, "lower_torso")), t2 = theta(body(s0, "upper_torso")), t3 = theta(body(s0, "head"));
  const double N_lumbar = static_axial_force(W_lumbar, t1, t2), N_neck = static_axial_force(W_neck, t2, t3);
  EXPECT_NEAR(lumbar.values.front(), N_lumbar, 0.01 * W_lumbar);
  EXPECT_NEAR(neck.values.front(), N_neck, 0.01 * W_neck);
  // The settled posture is upright (the chord within 0.1 rad of vertical, checked), so it is the
  // weight itself to within the cosine (0.5 %) plus the 1 % above.
  EXPECT_LT(std::abs(0.5 * (t1 + t2)), 0.1);
  EXPECT_NEAR(lumbar.values.front(), -W_lumbar, 0.015 * W_lumbar);
  for (const auto& [name, value] : rec.facts.initial_loads)
    if (name.find("back") != std::string::npos) EXPECT_EQ(value, 0.0) << name;  // the seat back is not touched
  std::cout << "static lumbar " << lumbar.values.front() << " N (expected " << N_lumbar << "), neck " << neck.values.front()
            << " N (expected " << N_neck << ")\n";

  // The plane holds to round-off through seating and the pulse: every mass centre keeps its y and
  // every segment turns about y only (1e-12: nothing can move a body out of the plane, as the tree
  // has no such coordinate; only the sums that place it round).
  double worst = 0.0;
  for (const sim::Snapshot& s : rec.snapshots)
    for (const sim::SnapBody& b : s.bodies) {
      const sim::SnapBody& b0 = body(s0, b.name);
      worst = std::max({worst, std::abs(b.p_WBcm.y() - b0.p_WBcm.y()), (b.R_WB.col(1) - Vector3d::UnitY()).norm()});
    }
  EXPECT_LT(worst, 1e-12);

  // The pulse loads the spine: 20 g on the upper body through a cushion, so the peak compression
  // exceeds ten times the static weight (half the sled's peak; a spring-mass under a half-sine-like
  // pulse longer than its period follows at least the pulse). SOM-TA 2.2: the mass centres ahead
  // of the spine (e1, e2) bend it forward (flexion, positive moment) under +Gz.
  size_t peak = 0;
  for (size_t i = 0; i < lumbar.values.size(); ++i)
    if (lumbar.values[i] < lumbar.values[peak]) peak = i;
  EXPECT_LT(lumbar.values[peak], -10.0 * W_lumbar);
  EXPECT_GT(lumbar_m.values[peak], 0.0);
  std::cout << "peak lumbar " << lumbar.values[peak] << " N at t = " << rec.time[peak] << " s, moment " << lumbar_m.values[peak]
            << " N*m; largest out-of-plane " << worst << "\n";
}

// A deck bends an arc beam like a hinge: `joints: {neck: 23}` (SOM-TA figure 43's head forward
// of the torso) turns the head 23° from the upper torso about +y at t = 0, before any settling.
TEST(Occupant2D, DeckBendsAnArcBeamByItsAngle) {
  const fs::path source = fs::path(SEATSIM_TEST_DATA_DIR) / "solver" / "somta2d_vertical.yaml";
  const fs::path dir = fs::temp_directory_path() / "seatsim_occupant2d_angle";
  fs::create_directories(dir);
  std::ifstream in(source);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string plain = "position: {pelvis: [0, 0, 0.7]}";
  ASSERT_NE(text.find(plain), std::string::npos);
  text.replace(text.find(plain), plain.size(), "position: {pelvis: [0, 0, 0.7], joints: {neck: 23}}");
  const fs::path deck = dir / "deck.yaml";
  std::ofstream(deck) << text;
  const sim::solver::Model m = sim::solver::build_model(sim::load_deck(deck));
  const sim::solver::State s = sim::solver::initial_state(m);
  const auto angle_about_y = [&](const char* name) {
    const Eigen::Matrix3d R = s.data.X_WB[m.tree.body(name)].R();
    return std::atan2(R(0, 2), R(0, 0));
  };
  // 1e-12 rad: the arc beam's bending coordinate is the relative angle itself.
  EXPECT_NEAR(angle_about_y("occ.head") - angle_about_y("occ.upper_torso"), 23.0 * sim::kPi / 180.0, 1e-12);
  fs::remove_all(dir);
}

// The criteria see the arc beams as the spine's and neck's load cells: the lumbar criterion of
// 14 CFR 25.562 (compression) reads the lumbar spine's axial force, Nij the neck's force and moment.
TEST(Occupant2D, ArcBeamLoadsHaveTheLoadCellRoles) {
  const fs::path deck = fs::path(SEATSIM_TEST_DATA_DIR) / "solver" / "somta2d_vertical.yaml";
  const sim::solver::Model m = sim::solver::build_model(sim::load_deck(deck));
  const sim::CriteriaMapping map = sim::solver::criteria_mapping(m);
  auto has = [&](const std::string& channel, sim::Body body, sim::Kind kind, sim::Axis axis) {
    for (const sim::ChannelRole& r : map.roles)
      if (r.channel == channel) return r.occupant == "occ" && r.body == body && r.kind == kind && r.axis == axis;
    return false;
  };
  EXPECT_TRUE(has("occ.lumbar_spine.force.axial", sim::Body::Lumbar, sim::Kind::Force, sim::Axis::Z));
  EXPECT_TRUE(has("occ.lumbar_spine.moment.bending", sim::Body::Lumbar, sim::Kind::Moment, sim::Axis::Y));
  EXPECT_TRUE(has("occ.neck.force.axial", sim::Body::UpperNeck, sim::Kind::Force, sim::Axis::Z));
  EXPECT_TRUE(has("occ.neck.moment.bending", sim::Body::UpperNeck, sim::Kind::Moment, sim::Axis::Y));
}

}  // namespace
