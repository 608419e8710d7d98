// Discrete nonlinear springs (springs[i]): a block tethered to the sled against the closed forms
// of a mass on a one-sided linear spring (its stretch, its release speed, in tension and in
// compression), the permanent set and rebound speed a hysteresis slope gives, the peak of the
// helicopter thesis's three-slope webbing law, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/core/error.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;

// A 10 kg block (equal principal inertias), no gravity, moving along +x at {speed} from x = 0.3 m,
// on a spring from the sled point {anchor} to the block's centre; {law} gives the spring's keys.
std::string tethered_block(const std::string& speed, const std::string& anchor, const std::string& law,
                           const std::string& mass = "10", const std::string& t_end = "0.5") {
  return R"(title: tethered block
units: SI
environment: {gravity: 0}
occupants:
  - name: occ
    model:
      name: block
      units: SI
      segments:
        - {name: block, parent: ~, mass: )" + mass + R"(, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1],
           ellipsoids: [{name: block, semi_axes: [0.05, 0.05, 0.05]}]}
    position: {pelvis: [0.3, 0.1, 0.5], velocity: [)" + speed + R"(, 0, 0]}
    seating: {method: none}
    output_points: [{name: centre, segment: block, frame: world, quantities: [velocity]}]
springs:
  - name: tether
    ends: [{body: sled, point: )" + anchor + R"(}, {body: occ.block}]
)" + law + R"(
pulse: {}
solver: {t_end: )" + t_end + R"(, integrator: rk4, dt: 1e-4}
output: {channel_interval: 0.0001, print_interval: 0.05, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

constexpr const char* kLinear = "    loading: {x: [0, 1], y: [0, 1000]}";  // k = 1000 N/m, ω = 10 rad/s on 10 kg

double largest(const sim::Channel& c) { return *std::max_element(c.values.begin(), c.values.end()); }

double final_speed(const sim::Recording& r) { return channel(r, "occ.centre.velocity.x").values.back(); }

// While taut the stretch is (v0/ω) sin ωt; at t = π/ω it goes slack and the block leaves at −v0.
void expect_half_sine_then_release(const sim::Recording& r) {
  const sim::Channel& x = channel(r, "spring.tether.deformation");
  const sim::Channel& f = channel(r, "spring.tether.force");
  const double release = std::numbers::pi / 10.0;
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double t = r.time[k];
    if (t < release) {
      EXPECT_NEAR(x.values[k], 0.2 * std::sin(10.0 * t), 1e-9) << "t = " << t;
      EXPECT_NEAR(f.values[k], 1000.0 * x.values[k], 1e-9) << "t = " << t;
    } else if (t > release + 1e-3) {
      EXPECT_LT(x.values[k], 0.0) << "slack after the release, t = " << t;
      EXPECT_EQ(f.values[k], 0.0) << "t = " << t;
    }
  }
  EXPECT_NEAR(final_speed(r), -2.0, 1e-6);
}

TEST(DiscreteSpring, ATetherInTensionStretchesAsAHalfSineAndReleasesAtTheSameSpeed) {
  expect_half_sine_then_release(run_deck_text("spring_tension", tethered_block("2", "[-0.2, 0.1, 0.5]", kLinear)));
}

TEST(DiscreteSpring, ABumperInCompressionPushesBackTheSameWay) {
  const sim::Recording r = run_deck_text(
      "spring_compression", tethered_block("2", "[0.8, 0.1, 0.5]", std::string(kLinear) + "\n    acts_in: compression"));
  expect_half_sine_then_release(r);
}

// Loading k = 1000 N/m to x_max = 0.2 m (200 N), unloading along a 4000 N/m line: the set is
// 0.2 − 200/4000 = 0.15 m and the energy returned (200²/(2·4000) = 5 J of the 20 J) sends the
// block back at v0·sqrt(k/k_h) = 1 m/s.
TEST(DiscreteSpring, AHysteresisSlopeLeavesThePermanentSetAndTheReboundSpeedOfItsLoop) {
  const sim::Recording r = run_deck_text(
      "spring_hysteresis", tethered_block("2", "[-0.2, 0.1, 0.5]", std::string(kLinear) + "\n    hysteresis_slope: 4000"));
  const sim::Channel& x = channel(r, "spring.tether.deformation");
  const sim::Channel& f = channel(r, "spring.tether.force");
  EXPECT_NEAR(largest(x), 0.2, 1e-6);
  EXPECT_NEAR(final_speed(r), -1.0, 1e-5);
  // Where the force reaches 0 on the way back: the set.
  size_t peak = 0;
  for (size_t k = 0; k < x.values.size(); ++k)
    if (x.values[k] > x.values[peak]) peak = k;
  size_t zero = peak;
  while (zero < f.values.size() && f.values[zero] > 0.0) ++zero;
  ASSERT_LT(zero, f.values.size());
  EXPECT_NEAR(x.values[zero], 0.15, 3e-4) << "the set, to the 1 m/s × 0.1 ms of one sample";
}

// The helicopter thesis's seat-support webbing (helicopter-seat.md §2.2, COMBIN39, elastic): an
// 80 kg mass at 3 m/s (360 J) stretches it past the first knee (80 J at 0.04 m) to x_max with
// 80 + 4000 d + ½ k₂ d² = 360, k₂ = 800/0.10859, and comes back at 3 m/s.
TEST(DiscreteSpring, TheThreeSlopeWebbingLawStopsAMassWhereItsWorkEqualsTheKineticEnergy) {
  const sim::Recording r = run_deck_text(
      "spring_three_slope",
      tethered_block("3", "[-0.2, 0.1, 0.5]", "    loading: {x: [0, 0.04, 0.14859, 0.245], y: [0, 4000, 4800, 11300]}", "80",
                     "0.25"));  // before the block, back at 3 m/s, passes the anchor and stretches it again
  const double k2 = 800.0 / 0.10859, d = (-4000.0 + std::sqrt(4000.0 * 4000.0 + 2.0 * k2 * 280.0)) / k2;
  EXPECT_NEAR(largest(channel(r, "spring.tether.deformation")), 0.04 + d, 1e-6);
  EXPECT_NEAR(final_speed(r), -3.0, 1e-5);
  EXPECT_LT(max_abs(channel(r, "energy.balance_error")), 1e-6 * 360.0) << "the spring's work is in the balance";
}

TEST(DiscreteSpring, CheckListsTheSpringWithItsEnds) {
  const fs::path dir = fresh_dir("spring_check");
  const fs::path deck = write_text(dir / "deck.yaml", tethered_block("2", "[-0.2, 0.1, 0.5]", std::string(kLinear) + "\n    hysteresis_slope: 4000"));
  const ExeResult r = run_seatsim("check \"" + deck.string() + "\"", dir / "check.log");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("springs: 1\n  tether (tension, sled to occ.block, 2-point table, hysteresis)"), std::string::npos)
      << r.output;
}

// The error load_deck gives for the tethered block with its spring's keys {law} and its body end
// {body} instead of occ.block.
std::string refusal(const std::string& name, const std::string& law, const std::string& body = "occ.block") {
  std::string text = tethered_block("2", "[-0.2, 0.1, 0.5]", law);
  text.replace(text.find("{body: occ.block}"), 17, "{body: " + body + "}");
  try {
    (void)sim::load_deck(write_text(fresh_dir(name) / "deck.yaml", text));
  } catch (const sim::InputError& e) {
    return e.key_path() + ": " + e.message();
  }
  return "accepted";
}

TEST(DiscreteSpring, BadSpringsAreRefusedNamingTheKey) {
  EXPECT_EQ(refusal("spring_unloading", std::string(kLinear) + "\n    unloading: {x: [0, 1], y: [0, 500]}"),
            "springs[0].unloading: an unloading table needs a hysteresis_slope (the slope between the two tables)");
  EXPECT_EQ(refusal("spring_segment", kLinear, "occ.knee"),
            "springs[0].ends[1].body: occupant 'occ' has no segment 'knee' (segments: block)");
  EXPECT_EQ(refusal("spring_nobody", kLinear, "nobody.block"),
            "springs[0].ends[1].body: expected sled or <occupant>.<segment>, found 'nobody.block'");
  EXPECT_EQ(refusal("spring_sled", kLinear, "sled"), "springs[0].ends: both ends are on the sled: the spring would act on nothing");
}

}  // namespace
