// app/minimum_pulse.h: the minimum-pulse triangle the report draws for a standard pulse, built from
// each standard's requirement (sim/pulse/standard_pulse.h), its direction in sled axes, and the
// generated standard pulse lying over it along that direction.
#include <gtest/gtest.h>

#include <cmath>

#include "app/minimum_pulse.h"
#include "sim/pulse/attitude.h"
#include "sim/pulse/crash_pulse.h"

namespace {

using sim::pulse::PulseRequirement;
using sim::pulse::PulseStandard;

// The impact direction in sled axes the way a run records it: R_WS of the first snapshot.
sim::Recording recording_of(PulseStandard s, bool yaw_right = false) {
  const PulseRequirement& req = sim::pulse::requirement(s);
  sim::pulse::StandardPulseOptions o;
  o.yaw_right = yaw_right;
  const sim::pulse::CrashPulse pulse = sim::pulse::standard_pulse(s, o);
  sim::Recording rec;
  rec.facts.pulse["standard"] = req.name;
  rec.snapshots.emplace_back();
  rec.snapshots.back().R_WS = pulse.R_WS0();
  return rec;
}

// Peak, rise time and area (= Δv) of the triangle are the requirement's figures, for every standard.
TEST(MinimumPulse, TriangleHasEachRequirementsPeakRiseTimeAndDeltaV) {
  for (PulseStandard s : sim::pulse::all_pulse_standards()) {
    const PulseRequirement& req = sim::pulse::requirement(s);
    const report::MinimumPulse m = app::minimum_pulse(req, Eigen::Vector3d::UnitX());
    SCOPED_TRACE(req.name);
    EXPECT_EQ(m.t_start, 0.0);
    EXPECT_DOUBLE_EQ(m.peak, -req.peak_min);  // a deceleration: negative along the impact velocity
    EXPECT_DOUBLE_EQ(m.rise_time, req.time_to_peak_max);
    EXPECT_LT(m.rise_time, m.duration);  // a triangle, falling after its apex
    // Area of the triangle (0, 0) – (rise, |peak|) – (duration, 0); relative 1e-12: round-off of two products.
    EXPECT_NEAR(0.5 * std::abs(m.peak) * m.duration, req.delta_v_min, 1e-12 * req.delta_v_min);
    EXPECT_DOUBLE_EQ(m.velocity_change, req.delta_v_min);
    EXPECT_NE(m.label.find(req.name + " minimum"), std::string::npos) << m.label;
  }
  // The 25.562 figures in their own units: 14 g within 0.08 s, 35 ft/s; 16 g within 0.09 s, 44 ft/s.
  const report::MinimumPulse t1 = app::minimum_pulse(sim::pulse::requirement(PulseStandard::Part25Test1), Eigen::Vector3d::UnitX());
  EXPECT_NEAR(-t1.peak / sim::kStandardGravity, 14.0, 1e-12);
  EXPECT_NEAR(t1.rise_time, 0.08, 1e-15);
  EXPECT_NEAR(0.5 * -t1.peak * t1.duration / sim::kFoot, 35.0, 1e-9);
  const report::MinimumPulse t2 = app::minimum_pulse(sim::pulse::requirement(PulseStandard::Part25Test2), Eigen::Vector3d::UnitX());
  EXPECT_EQ(t2.label, "14 CFR 25.562(b)(2) Test 2 minimum: 16 g within 90 ms");
  EXPECT_NEAR(0.5 * -t2.peak * t2.duration / sim::kFoot, 44.0, 1e-9);
}

// The direction comes from the recording: Test 1 decelerates 60° from the longitudinal axis (the
// seat pitched 30° nose-down, the impact straight down), Test 2 along the 10°-yawed axis.
TEST(MinimumPulse, DirectionIsTheImpactVelocityInSledAxes) {
  const double c30 = std::cos(30.0 * sim::kDegree), s30 = std::sin(30.0 * sim::kDegree);
  const double c10 = std::cos(10.0 * sim::kDegree), s10 = std::sin(10.0 * sim::kDegree);
  const auto direction = [](const sim::Recording& rec) {
    const std::optional<report::MinimumPulse> m = app::minimum_pulse(rec);
    EXPECT_TRUE(m.has_value());
    return m ? m->direction_S : std::array<double, 3>{};
  };
  // Round-off of one rotation: 1e-15.
  const auto t1 = direction(recording_of(PulseStandard::Part25Test1));
  EXPECT_NEAR(t1[0], s30, 1e-15);  // cos 60° of the longitudinal axis
  EXPECT_EQ(t1[1], 0.0);
  EXPECT_NEAR(t1[2], -c30, 1e-15);
  const auto t2 = direction(recording_of(PulseStandard::Part25Test2));
  EXPECT_NEAR(t2[0], c10, 1e-15);
  EXPECT_NEAR(t2[1], -s10, 1e-15);  // yawed left: the floor moves toward the seat's right
  EXPECT_EQ(t2[2], 0.0);
  const auto t2r = direction(recording_of(PulseStandard::Part25Test2, true));
  EXPECT_NEAR(t2r[1], s10, 1e-15);
}

TEST(MinimumPulse, NoneForTabulatedPulsesOrUnknownNames) {
  sim::Recording rec = recording_of(PulseStandard::Part25Test2);
  rec.facts.pulse["standard"] = "a standard seatsim does not know";
  EXPECT_FALSE(app::minimum_pulse(rec).has_value());
  rec.facts.pulse.erase("standard");
  rec.facts.pulse["initial_velocity"] = "14.9 m/s";
  EXPECT_FALSE(app::minimum_pulse(rec).has_value());
}

// The generated standard pulse, projected on the plot's direction u, is the minimum's sign and
// lies over it: it reaches the minimum peak no later than the minimum's apex, and its Δv is the
// triangle's area. (The generator's triangle is isosceles when Δv/peak is shorter than the rise
// limit, so its apex comes earlier; docs/report.md.)
TEST(MinimumPulse, GeneratedStandardPulseLiesOverItsMinimum) {
  for (PulseStandard s : sim::pulse::all_pulse_standards()) {
    const PulseRequirement& req = sim::pulse::requirement(s);
    if (std::isfinite(req.peak_max)) continue;  // military: the generator uses the middle of the band
    SCOPED_TRACE(req.name);
    const sim::pulse::CrashPulse pulse = sim::pulse::standard_pulse(s);
    const report::MinimumPulse m = *app::minimum_pulse(recording_of(s));
    const Eigen::Vector3d u(m.direction_S[0], m.direction_S[1], m.direction_S[2]);
    const sim::pulse::PulseFigures f = sim::pulse::figures_along(pulse, -u);  // deceleration positive
    EXPECT_NEAR(-f.peak, m.peak, 1e-9 * req.peak_min);  // the generator uses the minimum peak; round-off only
    EXPECT_LE(f.time_of_peak, m.t_start + m.rise_time + 1e-12);
    EXPECT_NEAR(f.delta_v, m.velocity_change, 1e-9 * req.delta_v_min);
    // At t = 0 the sled moves at Δv along u (the velocity plot starts there).
    EXPECT_NEAR(pulse.velocity_S0(0.0).dot(u), req.delta_v_min, 1e-9 * req.delta_v_min);
  }
}

}  // namespace
