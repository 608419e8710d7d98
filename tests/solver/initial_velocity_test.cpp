// Initial velocities: an occupant rides on its sled at t = 0 (a pitching sled carries every body
// at ω × r), and the deck's root angular velocity and joint rates appear at t = 0 as given; a
// free symmetric top started spinning follows the closed-form torque-free motion.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/multibody/kinematics.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/seating.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// The three-link occupant (kThreeLinkSegments), no gravity, no contacts; {position} and {pulse}
// are filled in per test.
std::string three_link_deck(const std::string& position, const std::string& pulse, const std::string& seating = "none") {
  return R"(title: initial velocity
units: SI
environment: {gravity: 0}
occupants:
  - name: occ
    model:
      name: three-link
      units: SI
      segments:
)" + std::string(kThreeLinkSegments) + R"(    position: )" + position + R"(
    seating: {method: )" + seating + R"(, duration: 0.2 s}
pulse: )" + pulse + R"(
solver: {t_end: 0.01, integrator: rk4, dt: 1e-3}
output: {channel_interval: 0.001, print_interval: 0.005, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

sim::solver::Model model_of(const std::string& name, const std::string& text) {
  const fs::path deck = write_text(fresh_dir(name) / (name + ".yaml"), text);
  return sim::solver::build_model(sim::load_deck(deck));
}

// The state the run starts from: configured, seated per the deck, belts fitted.
sim::solver::State start_state(const sim::solver::Model& m) {
  sim::solver::State s = sim::solver::initial_state(m);
  sim::RunFacts facts;
  sim::solver::seat_occupants(m, s, facts);
  return s;
}

// Every body moves as a point of the sled: v = v_S + ω_S × (p − p_S), ω = ω_S.
void expect_rides_on_sled(const sim::solver::Model& m, const sim::solver::State& s) {
  const sim::pulse::SledKinematics sled = m.pulse.at(0.0);
  const Vector3d w_WS_W = sled.R_WS * sled.w_WS_S;
  ASSERT_GT(w_WS_W.norm(), 1.0);
  for (int b = 0; b < m.tree.nbody; ++b) {
    const Vector3d p_WBo = s.data.X_WB[b].p();
    const Vector3d expected_v = sled.v_WSo_W + w_WS_W.cross(p_WBo - sled.p_WSo_W);
    EXPECT_LT((sim::mb::v_WBo_W(s.data, b) - expected_v).norm(), 1e-12) << "body " << b;
    EXPECT_LT((sim::mb::w_WB_W(s.data, b) - w_WS_W).norm(), 1e-12) << "body " << b;
  }
}

constexpr const char* kPitchingSled = "{initial_velocity: [12, 0, 0], attitude_rate: [0, 2, 0]}";
constexpr const char* kSeatedPosition = "{pelvis: [0.3, 0.1, 0.5]}";

TEST(InitialVelocity, APitchingSledCarriesItsOccupantAtOmegaCrossR) {
  const sim::solver::Model m = model_of("pitching_sled", three_link_deck(kSeatedPosition, kPitchingSled));
  expect_rides_on_sled(m, start_state(m));
}

TEST(InitialVelocity, ASettledOccupantRidesOnThePitchingSledToo) {
  const sim::solver::Model m = model_of("pitching_sled_settled", three_link_deck(kSeatedPosition, kPitchingSled, "settle"));
  expect_rides_on_sled(m, start_state(m));
}

TEST(InitialVelocity, OccupantKineticEnergyOnAPitchingSledIsThatOfTheRigidMotion) {
  // Issue 22: with attitude_rate [0, 2, 0] the occupant started at rest (0 J).
  const sim::solver::Model m = model_of("pitching_sled_energy", three_link_deck(kSeatedPosition, "{attitude_rate: [0, 2, 0]}"));
  const sim::solver::State s = start_state(m);
  EXPECT_GT(sim::solver::mechanical_energy(m, s), 0.1);
}

TEST(InitialVelocity, TheDecksRootAngularVelocityAndJointRatesAppearAtTimeZeroAsGiven) {
  const std::string position =
      "{pelvis: [0.3, 0.1, 0.5], orientation: [20 deg, -10 deg, 5 deg], velocity: [1, -2, 0.5], "
      "angular_velocity: [0.5, -1, 2], joints: {lumbar: [10 deg, 20 deg, 5 deg], neck: 15 deg}, "
      "joint_rates: {lumbar: [1, 2, 3], neck: 4}}";
  const sim::solver::Model m = model_of("joint_rates", three_link_deck(position, "{attitude: {yaw: 30 deg}}"));
  const sim::solver::State s = start_state(m);
  const sim::pulse::SledKinematics sled = m.pulse.at(0.0);
  const sim::solver::OccupantModel& occ = m.occupants[0];
  const int pelvis = occ.first_body, torso = pelvis + 1, head = pelvis + 2;
  EXPECT_LT((sim::mb::w_WB_W(s.data, pelvis) - sled.R_WS * Vector3d(0.5, -1, 2)).norm(), 1e-12);
  EXPECT_LT((sim::mb::v_WBo_W(s.data, pelvis) - sled.R_WS * Vector3d(1, -2, 0.5)).norm(), 1e-12);
  // The torso's angular velocity relative to the pelvis, in the torso's segment axes.
  const Matrix3d R_WG_torso = s.data.X_WB[torso].R() * occ.R_BG[1];
  const Vector3d w_rel_G = R_WG_torso.transpose() * (sim::mb::w_WB_W(s.data, torso) - sim::mb::w_WB_W(s.data, pelvis));
  EXPECT_LT((w_rel_G - Vector3d(1, 2, 3)).norm(), 1e-12) << w_rel_G.transpose();
  // The neck hinge turns at 4 rad/s about its axis (y in its joint frame).
  const Vector3d w_rel_W = sim::mb::w_WB_W(s.data, head) - sim::mb::w_WB_W(s.data, torso);
  EXPECT_NEAR(w_rel_W.norm(), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.mb.v[m.tree.body_v_adr[head]], 4.0);
}

TEST(InitialVelocity, CheckPrintsTheSledsAttitudeRateAndTheOccupantsInitialMotion) {
  const std::string position = "{pelvis: [0.3, 0.1, 0.5], angular_velocity: [0.5, -1, 2], joint_rates: {neck: 4}}";
  const fs::path dir = fresh_dir("check_rates");
  const fs::path deck = write_text(dir / "deck.yaml", three_link_deck(position, kPitchingSled));
  const ExeResult r = run_seatsim("check \"" + deck.string() + "\"", dir / "check.log");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("attitude rate     [0, 2, 0] rad/s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("initial angular velocity [0.5, -1, 2] rad/s in S"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("initial rate of neck 4 rad/s"), std::string::npos) << r.output;
}

TEST(InitialVelocity, ARateForAJointThatCannotTurnIsRefusedNamingIt) {
  const std::string position = "{pelvis: [0.3, 0.1, 0.5], joint_rates: {neck: [1, 2, 3]}}";
  try {
    model_of("bad_joint_rate", three_link_deck(position, "{}"));
    FAIL() << "a hinge given three rates was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("joint_rates"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("takes one rate"), std::string::npos) << e.what();
  }
}

// A free symmetric top (I1 = I2 = 0.2, I3 = 0.3 kg·m²) started spinning at ω_B = (2, 0, 5) rad/s:
// torque-free, R(t) = Rot(L̂, Ω_p t) · R0 · Rot(z, ψ̇ t) with the precession Ω_p = |L| / I1 and the
// body spin ψ̇ = ω3 (I1 − I3) / I1 (Goldstein §5.6), and the kinetic energy constant.
TEST(InitialVelocity, AFreeSymmetricTopFollowsTheTorqueFreeClosedForm) {
  const std::string text = R"(title: symmetric top
units: SI
environment: {gravity: 0}
occupants:
  - name: top
    model:
      name: top
      units: SI
      segments:
        - {name: body, parent: ~, mass: 5, com: [0, 0, 0], inertia: [0.2, 0.2, 0.3],
           ellipsoids: [{name: body, semi_axes: [0.1, 0.1, 0.05]}]}
    position: {pelvis: [0, 0, 1], angular_velocity: [2, 0, 5]}
    seating: {method: none}
pulse: {}
solver: {t_end: 0.5, integrator: rk4, dt: 1e-4}
output: {channel_interval: 0.01, print_interval: 0.05, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
  const sim::Recording rec = run_deck_text("symmetric_top", text);
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const double I1 = 0.2, I3 = 0.3;
  const Vector3d w0(2, 0, 5);
  const Vector3d L = Vector3d(I1, I1, I3).cwiseProduct(w0);
  const double precession = L.norm() / I1, spin = w0.z() * (I1 - I3) / I1;
  ASSERT_GE(rec.snapshots.size(), 11u);
  for (const sim::Snapshot& snap : rec.snapshots) {
    const double t = snap.time;
    const Matrix3d expected = Eigen::AngleAxisd(precession * t, L.normalized()).toRotationMatrix() *
                              Eigen::AngleAxisd(spin * t, Vector3d::UnitZ()).toRotationMatrix();
    // RK4 at ω dt ≈ 1e-3: a global error near 1e-10 rad; 1e-8 would still see a 1e-6 rate error.
    EXPECT_LT((body(snap, "body").R_WB - expected).norm(), 1e-8) << "t = " << t;
  }
  const sim::Channel& kinetic = channel(rec, "energy.kinetic");
  const double T0 = 0.5 * w0.dot(L);
  for (double T : kinetic.values) EXPECT_NEAR(T, T0, 1e-9 * T0);
}

}  // namespace
