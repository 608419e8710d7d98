// Tests sim/solver/seat_pan.cpp: the seat-pan acceleration formed from the pan's sampled
// position in the sled frame and the sled's motion is the second derivative in W of the point's
// path, expressed in S, on a sled that translates, accelerates and turns (yaw and pitch rates):
// the frame terms α × r, ω × (ω × r) and the Coriolis term 2 ω × ṙ are all there.
#include "sim/solver/seat_pan.h"

#include <gtest/gtest.h>

namespace sim::solver {
namespace {

using Eigen::Vector3d;

TEST(SeatPan, AccelerationIsThePathsSecondDerivativeInWExpressedInS) {
  Model m;
  pulse::CrashPulseSpec spec;
  spec.v0_S0 = Vector3d(10.0, 0.0, -2.0);
  spec.attitude_rate0 = Vector3d(2.0, 0.5, 0.0);  // ψ̇, θ̇: ω turns in S, so α ≠ 0 too
  spec.linear_accel[0] = Table1D({0.0, 1.0}, {-50.0, -50.0});
  m.pulse = pulse::CrashPulse(spec);
  m.output.channel_interval = 1e-3;
  OccupantModel o;
  o.name = "o";
  o.seat_pan = SeatPanModel{0, Vector3d::Zero()};
  m.occupants.push_back(o);
  // The pan strokes down its seat: a quadratic path in S, which the differences take exactly.
  const auto r_S = [](double t) { return Vector3d(0.1 + 0.3 * t, -0.05 + 0.2 * t * t, 0.4 - 1.5 * t + 4.0 * t * t); };
  Recording rec;
  for (int k = 0; k <= 200; ++k) rec.time.push_back(k * 1e-3);
  for (int i = 0; i < 3; ++i) {
    const size_t c = rec.add_channel(std::string("o.seat_pan.position.") + "xyz"[i], "m", "o_kinematics", "length");
    for (double t : rec.time) rec.channels[c].values.push_back(r_S(t)[i]);
  }
  add_seat_pan_accelerations(m, rec);
  const Channel* a[3] = {rec.find("o.seat_pan.accel.x"), rec.find("o.seat_pan.accel.y"), rec.find("o.seat_pan.accel.z")};
  ASSERT_TRUE(a[0] && a[1] && a[2]);
  // The point in W, and its second derivative by a fine central difference (δ = 0.1 ms: error
  // δ²/12 |p''''| ≈ 1e-8 m/s² and round-off ≈ 1e-8 m/s² of accelerations of about 60 m/s²).
  const auto p_W = [&](double t) {
    const pulse::SledKinematics k = m.pulse.at(t);
    return Vector3d(k.p_WSo_W + k.R_WS * r_S(t));
  };
  const double d = 1e-4;
  for (size_t k = 0; k < rec.time.size(); ++k) {
    const double t = rec.time[k];
    const Vector3d want = m.pulse.at(t).R_WS.transpose() * (p_W(t + d) - 2.0 * p_W(t) + p_W(t - d)) / (d * d);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(a[i]->values[k], want[i], 1e-5) << "t = " << t << ", axis " << i;
  }
  // Without its terms of the turning frame the answer would be far off: the check can fail.
  const double t = 0.1;
  EXPECT_GT((m.pulse.at(t).a_WSo_S - Vector3d(a[0]->values[100], a[1]->values[100], a[2]->values[100])).norm(), 1.0);
}

TEST(SeatPan, TooFewSamplesGiveNoChannel) {
  Model m;
  OccupantModel o;
  o.name = "o";
  o.seat_pan = SeatPanModel{};
  m.occupants.push_back(o);
  Recording rec;
  rec.time = {0.0, 1e-4, 2e-4};
  for (const char* axis : {"x", "y", "z"}) {
    const size_t c = rec.add_channel(std::string("o.seat_pan.position.") + axis, "m", "o_kinematics", "length");
    rec.channels[c].values = {0.0, 0.0, 0.0};
  }
  add_seat_pan_accelerations(m, rec);
  EXPECT_EQ(rec.find("o.seat_pan.accel.z"), nullptr);
}

}  // namespace
}  // namespace sim::solver
