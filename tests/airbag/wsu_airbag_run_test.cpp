// The WSU driver bag in runs: the HSRI sample (samples/hsri-driver-airbag) in SI and english units
// gives the same channels, its column collapses at FMAX, and bad wsu_airbags input exits 2 naming
// the key.
#include <gtest/gtest.h>

#include "../solver/solver_test_util.h"
#include "bad_bag_cases.h"

namespace {

using namespace solver_test;

const fs::path kSample = fs::path(SEATSIM_SOURCE_DIR) / "samples" / "hsri-driver-airbag";

const sim::Recording& si_run() {
  static const sim::Recording r = run_deck(kSample / "deck.yaml");
  return r;
}

// Units convert at the boundary: the english deck (written from the same SI values by
// make_decks.py) gives the SI deck's channels to 1e-9 of each channel's scale.
TEST(WsuAirbagRun, HsriSampleSiAndEnglishDecksGiveTheSameChannels) {
  const sim::Recording& si = si_run();
  const sim::Recording en = run_deck(kSample / "deck-english.yaml");
  ASSERT_FALSE(si.facts.diverged) << si.facts.divergence_message;
  for (const char* name : {"airbag.driver_bag.radius", "airbag.driver_bag.half_gap", "airbag.driver_bag.flat_length",
                           "airbag.driver_bag.pressure", "airbag.driver_bag.volume", "airbag.driver_bag.mass",
                           "airbag.driver_bag.inflow", "airbag.driver_bag.outflow", "airbag.driver_bag.bag_force",
                           "airbag.driver_bag.force", "airbag.driver_bag.column_travel", "driver.chest.position.x"}) {
    const auto &a = channel(si, name).values, &b = channel(en, name).values;
    ASSERT_EQ(a.size(), b.size()) << name;
    const double scale = max_abs(channel(si, name));
    ASSERT_GT(scale, 0.0) << name;
    for (size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k], b[k], 1e-9 * scale) << name << " t = " << si.time[k];
  }
}

// §2.5 in the sample: the torso's push reaches FMAX = 2 kN, the column strokes, and while it does
// the bag's force stays at FMAX within FOREPS = 1 N.
TEST(WsuAirbagRun, HsriSampleColumnCollapsesAtFmax) {
  const sim::Recording& r = si_run();
  const auto& travel = channel(r, "airbag.driver_bag.column_travel").values;
  const auto& F = channel(r, "airbag.driver_bag.bag_force").values;
  const auto& alpha = channel(r, "airbag.driver_bag.alpha").values;
  int collapsing = 0;
  for (size_t k = 1; k < travel.size(); ++k) {
    if (!(travel[k] > travel[k - 1]) || travel[k] >= 0.1) continue;
    ++collapsing;
    EXPECT_NEAR(F[k], 2000.0, 1.0) << "t = " << r.time[k];
    EXPECT_LT(alpha[k], 1.0) << "t = " << r.time[k];
  }
  EXPECT_GT(collapsing, 10);
  EXPECT_GT(max_abs(channel(r, "airbag.driver_bag.force")), 500.0);
}

// A ball deck with a WSU bag, for bad input.
std::string ball_deck() {
  return R"(title: ball into a WSU bag
units: SI
environment: {gravity: 0}
occupants:
  - name: occ
    model:
      name: ball
      units: SI
      segments:
        - {name: pelvis, parent: ~, mass: 5, com: [0, 0, 0], inertia: [0.02, 0.02, 0.02],
           ellipsoids: [{name: ball, semi_axes: [0.1, 0.1, 0.1]}]}
      accelerometers:
        - {name: ball, segment: pelvis, point: [0, 0, 0]}
    position: {pelvis: [0, 0, 1.0], velocity: [6, 0, 0]}
    seating: {method: none}
wsu_airbags:
  - name: bag
    center: [0.6, 0, 1.0]
    torso: occ.ball
    bodies: [occ.ball]
    gas_density: 1.2
    initial_radius: 0.14
    membrane_thickness: 4e-4
    membrane_modulus: 1.13e7
    rebound_modulus: 2.26e7
    inflation_start: 0.002
    inflation_end: 0.027
    inflow: 3.0
    torso_half_depth: 0.1
    bottomed_stiffness: 1e6
    max_collapse: 0.1
    collapse_force: 2000
    force_tolerance: 1
    vent_area: 2e-3
    discharge: 0.6
    full_force_deflection: 0.01
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.09, integrator: rk4, dt: 1e-4}
output: {channel_interval: 0.0005, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

TEST(WsuAirbagRun, BadInputExitsTwoNamingTheKey) {
  const std::string good = ball_deck();
  auto replace = [&](const std::string& from, const std::string& to) { return airbag_test::replaced(good, from, to); };
  const std::vector<airbag_test::BadBag> cases = {
      {"no_volume", replace("    initial_radius: 0.14\n", ""), "initial_radius"},
      {"no_inflow", replace("    inflow: 3.0\n", "    inflow: 0\n"), "inflow"},
      {"inflation_late", replace("    inflation_start: 0.002\n", "    inflation_start: 0.1\n"), "inflation_start"},
      {"inflation_ends_first", replace("    inflation_end: 0.027\n", "    inflation_end: 0.001\n"), "inflation_end"},
      {"passenger_no_length", replace("    center:", "    variant: passenger\n    torso_width: 0.3\n    center:"), "length"},
      {"driver_with_length", replace("    center:", "    length: 0.5\n    center:"), "length"},
      {"torso_not_a_body", replace("    torso: occ.ball\n", "    torso: occ.head\n"), "torso"},
      {"vent_too_large", replace("    vent_area: 2e-3\n", "    vent_area: 0.07\n"), "vent_area"},
  };
  airbag_test::expect_each_refused(cases, "wsu_bad_");
}

// The good ball deck runs: the bag inflates, the ball meets it and is pushed back.
TEST(WsuAirbagRun, BallIsStoppedByTheBag) {
  const sim::Recording r = run_deck_text("wsu_ball", ball_deck());
  ASSERT_FALSE(r.facts.diverged) << r.facts.divergence_message;
  EXPECT_GT(max_abs(channel(r, "airbag.bag.force")), 100.0);
  EXPECT_GT(max_abs(channel(r, "airbag.bag.flat_length")), 0.01);
}

}  // namespace

namespace {

// The passenger variant (cylinder of length L on a collapsing panel) in a run: the same state
// machine with the cylinder's geometry, G2 = λ and D4 = hE (A10).
TEST(WsuAirbagRun, BallIsStoppedByThePassengerBag) {
  std::string d = ball_deck();
  d.replace(d.find("    center:"), 0, "    variant: passenger\n    length: 0.4\n    torso_width: 0.3\n");
  d.replace(d.find("membrane_modulus: 1.13e7"), 24, "membrane_modulus: 4e7");
  d.replace(d.find("rebound_modulus: 2.26e7"), 23, "rebound_modulus: 8e7");
  const sim::Recording r = run_deck_text("wsu_ball_passenger", d);
  ASSERT_FALSE(r.facts.diverged) << r.facts.divergence_message;
  EXPECT_GT(max_abs(channel(r, "airbag.bag.force")), 100.0);
  EXPECT_GT(max_abs(channel(r, "airbag.bag.flat_length")), 0.01);
  // Before contact the volume is the cylinder's, π L R².
  const auto &R = channel(r, "airbag.bag.radius").values, &V = channel(r, "airbag.bag.volume").values;
  const auto& H = channel(r, "airbag.bag.flat_length").values;
  for (size_t k = 0; k < R.size() && H[k] == 0.0; ++k) ASSERT_NEAR(V[k], 3.14159265358979 * 0.4 * R[k] * R[k], 1e-12) << k;
}

}  // namespace
