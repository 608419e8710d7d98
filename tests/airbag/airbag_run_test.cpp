// A gas bag in a run: a ball flies into a bag fixed to the ground. The first law across the
// occupant and the gas, deployment by the sled's acceleration, and bad airbag input (exit 2 at the
// key).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "../solver/solver_test_util.h"
#include "bad_bag_cases.h"

namespace {

using namespace solver_test;

// A 5 kg ball of radius 0.1 m at 6 m/s toward a bag of radius 0.3 m centred 0.6 m ahead; no
// gravity. The inflator fills the bag (taut at about 17 ms) before the ball reaches it (33 ms).
std::string deck(const std::string& airbag_extra = "", const std::string& deploy = "{time: 0.002}",
                 const std::string& pulse = "{initial_velocity: [0, 0, 0]}", const std::string& attached = "ground") {
  return R"(title: ball into a bag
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
airbags:
  - name: bag
    radius: 0.3
    center: [0.6, 0, 1.0]
    attached_to: )" + attached + R"(
    bodies: [occ.ball]
    deploy: )" + deploy + R"(
    inflator:
      mass_flow: [[0, 0], [0.002, 4.0], [0.022, 4.0], [0.025, 0]]
      temperature: [[0, 600], [0.025, 600]]
    vents: [{area: 1.5e-3, discharge: 0.65}]
    permeability: 1e-7
    heat_transfer: 20
)" + airbag_extra + R"(pulse: )" + pulse + R"(
solver: {t_end: 0.09, integrator: rk4, dt: 2e-5}
output: {channel_interval: 0.0005, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

// The work the bag did on the ball is what the gas gave up: −W = ΔU − H_in + H_out + Q + p_a ΔV
// (the bag starts empty: U0 = V0 = 0), at every sample.
void expect_first_law(const sim::Recording& rec) {
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const auto& W = channel(rec, "energy.external_work").values;
  const auto& U = channel(rec, "airbag.bag.energy").values;
  const auto& H_in = channel(rec, "airbag.bag.enthalpy_in").values;
  const auto& H_out = channel(rec, "airbag.bag.enthalpy_out").values;
  const auto& Q = channel(rec, "airbag.bag.heat_lost").values;
  const auto& V = channel(rec, "airbag.bag.volume").values;
  const double scale = max_abs(channel(rec, "airbag.bag.enthalpy_in"));
  const double p_a = 101325.0;
  for (size_t k = 0; k < W.size(); ++k)
    ASSERT_NEAR(-W[k], U[k] - H_in[k] + H_out[k] + Q[k] + p_a * V[k], 1e-6 * scale) << "t = " << rec.time[k];
  // The bag threw the ball back (its force rose and fell to zero again) and kept some of its 90 J:
  // the vent carried it out.
  const auto& F = channel(rec, "airbag.bag.force").values;
  EXPECT_GT(max_abs(channel(rec, "airbag.bag.force")), 1000.0);
  EXPECT_EQ(F.back(), 0.0);
  EXPECT_LT(W.back(), -5.0);
  EXPECT_LT(rec.facts.energy_error, 1e-6);
}

TEST(AirbagRun, WorkOnTheOccupantIsWhatTheGasGaveUp) { expect_first_law(run_deck_text("airbag_energy", deck())); }

// The same for an ellipsoidal bag (its cap and face from the affine map of the sphere's).
TEST(AirbagRun, WorkOnTheOccupantIsWhatTheGasGaveUpInAnEllipsoidalBag) {
  std::string d = deck();
  d.replace(d.find("    radius: 0.3\n"), 16, "    shape: ellipsoid\n    semi_axes: [0.25, 0.35, 0.3]\n");
  // The face bounded by the ball's shadow (bag_geometry.h) lets the ball in deeper than the plane
  // cut did: it leaves the 0.25 m-deep bag after 0.09 s.
  d.replace(d.find("t_end: 0.09"), 11, "t_end: 0.16");
  expect_first_law(run_deck_text("airbag_energy_ellipsoid", d));
}

// D-1 in a run: the gas in the bag is what came in less what went out.
TEST(AirbagRun, MassInTheBagIsInflowLessOutflow) {
  const sim::Recording rec = run_deck_text("airbag_mass", deck());
  const auto& m = channel(rec, "airbag.bag.mass").values;
  const auto& in = channel(rec, "airbag.bag.inflow").values;
  const auto& out = channel(rec, "airbag.bag.outflow").values;
  // Trapezoid over the samples against the integrated mass: the flows are smooth between the
  // inflator table's points, so the quadrature error is O(Δt²); checked at 1e-3 of the mass.
  double integral = 0.0;
  for (size_t k = 1; k < m.size(); ++k) integral += 0.5 * (rec.time[k] - rec.time[k - 1]) * (in[k] + in[k - 1] - out[k] - out[k - 1]);
  EXPECT_NEAR(m.back(), integral, 1e-3 * max_abs(channel(rec, "airbag.bag.mass")));
  EXPECT_NEAR(max_abs(channel(rec, "airbag.bag.inflow")), 4.0, 1e-12);
}

// A crash sensor: the bag fires when |a_sled| reaches 5 g and fills after the delay.
TEST(AirbagRun, DeploysWhenTheSledAccelerationReachesTheThreshold) {
  const sim::Recording rec = run_deck_text(
      "airbag_sensor", deck("", "{acceleration: 5 g, delay: 0.004}",
                            "{initial_velocity: [0, 0, 0], acceleration: {x: [[0, 0], [0.02, -20 g], [0.09, -20 g]]}}", "sled"));
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const auto& in = channel(rec, "airbag.bag.inflow").values;
  // 5 g is reached at t = 5 ms; the inflator's time zero is 4 ms later, its flow 4 kg/s from 2 ms on.
  for (size_t k = 0; k < in.size(); ++k) {
    const double t = rec.time[k];
    if (t < 0.009 - 1e-9) ASSERT_EQ(in[k], 0.0) << t;
    if (t > 0.0115 && t < 0.03) ASSERT_NEAR(in[k], 4.0, 1e-9) << t;
  }
}

// The ball deck in english units, every number converted from the SI deck's (plain numbers take
// the english defaults: in, lbf·s²/in, lbf·s/in per s, in², psi, in/s/psi, lbf/in/s/K; K and s
// stay).
std::string english_deck() {
  const double in = 0.0254, lbf = 4.4482216152605, slinch = lbf / in, psi = lbf / (in * in);
  auto L = [&](double m) { return num(m / in); };
  return R"(title: ball into a bag
units: english
environment: {gravity: 0}
occupants:
  - name: occ
    model:
      name: ball
      units: english
      segments:
        - {name: pelvis, parent: ~, mass: )" + num(5 / slinch) + R"(, com: [0, 0, 0], inertia: [)" +
         num(0.02 / (lbf * in)) + ", " + num(0.02 / (lbf * in)) + ", " + num(0.02 / (lbf * in)) + R"(],
           ellipsoids: [{name: ball, semi_axes: [)" + L(0.1) + ", " + L(0.1) + ", " + L(0.1) + R"(]}]}
      accelerometers:
        - {name: ball, segment: pelvis, point: [0, 0, 0]}
    position: {pelvis: [0, 0, )" + L(1.0) + R"(], velocity: [)" + L(6) + R"(, 0, 0]}
    seating: {method: none}
airbags:
  - name: bag
    radius: )" + L(0.3) + R"(
    center: [)" + L(0.6) + ", 0, " + L(1.0) + R"(]
    attached_to: ground
    bodies: [occ.ball]
    deploy: {time: 0.002}
    inflator:
      mass_flow: [[0, 0], [0.002, )" + num(4.0 / slinch) + "], [0.022, " + num(4.0 / slinch) + R"(], [0.025, 0]]
      temperature: [[0, 600], [0.025, 600]]
    gas: {gas_constant: )" + num(287.05 / (in * in)) + ", ambient_pressure: " + num(101325.0 / psi) + R"(}
    vents: [{area: )" + num(1.5e-3 / (in * in)) + R"(, discharge: 0.65}]
    permeability: )" + num(1e-7 / (in / psi)) + R"(
    heat_transfer: )" + num(20.0 / (lbf / in)) + R"(
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.09, integrator: rk4, dt: 2e-5}
output: {channel_interval: 0.0005, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

// Units convert at the boundary: the english deck gives the SI deck's channels.
TEST(AirbagRun, EnglishAndSiDecksGiveTheSameChannels) {
  const sim::Recording si = run_deck_text("airbag_si", deck());
  const sim::Recording en = run_deck_text("airbag_english", english_deck());
  for (const char* name : {"airbag.bag.pressure", "airbag.bag.volume", "airbag.bag.mass", "airbag.bag.temperature",
                           "airbag.bag.inflow", "airbag.bag.outflow", "airbag.bag.force", "airbag.bag.energy",
                           "occ.ball.position.x"}) {
    const auto &a = channel(si, name).values, &b = channel(en, name).values;
    ASSERT_EQ(a.size(), b.size()) << name;
    const double scale = max_abs(channel(si, name));
    ASSERT_GT(scale, 0.0) << name;
    for (size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k], b[k], 1e-9 * scale) << name << " t = " << si.time[k];
  }
}

// The report plots the bag: pressure, volume and force panels; the channels are in channels/.
TEST(AirbagRun, ReportHasTheAirbagPanels) {
  const fs::path dir = fresh_dir("airbag_report");
  std::string d = deck();
  d.replace(d.find("report: false"), 13, "report: true");
  const fs::path file = write_text(dir / "deck.yaml", d);
  const ExeResult r = run_seatsim("run \"" + file.string() + "\" -o \"" + (dir / "out").string() + "\"", dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(dir / "out" / "report.html");
  for (const char* title : {"Airbag pressure (gauge)", "Airbag volume", "Airbag force on the occupants", "Airbag gas mass",
                            "Airbag gas inflow (inflator) and outflow (vents, fabric)"})
    EXPECT_NE(html.find(title), std::string::npos) << title;
  const std::string csv = read_text(dir / "out" / "channels" / "airbag_bag.csv");
  EXPECT_NE(csv.find("airbag.bag.pressure [Pa]"), std::string::npos);
}

// Bad airbag input: exit 2, the message naming the key.
TEST(AirbagRun, BadInputExitsTwoNamingTheKey) {
  const std::string good = deck();
  auto replace = [&](const std::string& from, const std::string& to) { return airbag_test::replaced(good, from, to); };
  const std::vector<airbag_test::BadBag> cases = {
      {"no_volume", replace("    radius: 0.3\n", ""), "radius"},
      {"ellipsoid_no_axes", replace("    radius: 0.3\n", "    shape: ellipsoid\n"), "semi_axes"},
      {"ellipsoid_with_radius", replace("    radius: 0.3\n", "    shape: ellipsoid\n    semi_axes: [0.3, 0.3, 0.2]\n    radius: 0.3\n"),
       "radius"},
      {"no_inflow", replace("      mass_flow: [[0, 0], [0.002, 4.0], [0.022, 4.0], [0.025, 0]]", "      mass_flow: [[0, 0], [0.025, 0]]"),
       "mass_flow"},
      {"no_inflator", replace("    inflator:\n      mass_flow: [[0, 0], [0.002, 4.0], [0.022, 4.0], [0.025, 0]]\n      temperature: [[0, 600], [0.025, 600]]\n", ""),
       "inflator"},
      {"vent_larger", replace("{area: 1.5e-3, discharge: 0.65}", "{area: 1.2, discharge: 0.65}"), "area"},
      {"vents_larger", replace("{area: 1.5e-3, discharge: 0.65}", "{area: 0.6}, {area: 0.6}"), "vents"},
      {"deploy_late", replace("{time: 0.002}", "{time: 0.1}"), "deploy.time"},
      {"deploy_none", replace("{time: 0.002}", "{delay: 0.001}"), "deploy"},
      {"k_one", replace("    heat_transfer: 20\n", "    heat_transfer: 20\n    gas: {k: 1.0}\n"), "k"},
      // A bag on a belt the deck does not have (the ball has no belts).
      {"belt_missing", replace("    attached_to: ground\n", "    attached_to: belt:lap\n"), "attached_to"},
      {"attached_unknown", replace("    attached_to: ground\n", "    attached_to: seat\n"), "attached_to"},
  };
  airbag_test::expect_each_refused(cases, "airbag_bad_");
}

}  // namespace
