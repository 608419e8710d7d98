// The seat-pan accelerometer of a run (sim/solver/seat_pan.cpp) and the DRI judged from it: on a
// rigid seat the pan's acceleration is the sled's, exactly; its DRI is the damped oscillator's
// closed-form response to the half-sine pulse (SOM-TA eqs. 104-105); and the DRI the run reports
// is what `seatsim criteria` computes from the run's own seat-pan channel file.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "fe_run_util.h"
#include "sim/criteria/dri.h"
#include "tests/criteria/dri_half_sine.h"

namespace {

namespace fs = std::filesystem;
using namespace fe_samples;

constexpr double kA = 15.0 * sim::kStandardGravity;  // m/s², the half-sine's peak
constexpr double kT = 0.1;                             // s, its duration
constexpr double kDt = 5e-5;                           // s, the channel interval and the table step

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// The SOM-TA 50th dummy on a rigid seat, a vertical half-sine of the sled tabulated at every
// channel sample (so the pulse's interpolant is the channel's), no seating, DRI asked for.
std::string half_sine_deck() {
  std::string x, y;
  for (int k = 0; k * kDt <= kT + 1e-12; ++k) {
    x += (k ? ", " : "") + number(k * kDt);
    y += (k ? ", " : "") + number(kA * std::sin(sim::kPi * k * kDt / kT));
  }
  return R"(title: Seat-pan DRI of a half-sine vertical pulse
occupants:
  - {name: occ, model: somta-part572-50th-3d, position: {pelvis: [0, 0, 0.6]}, seating: {method: none}}
seat:
  type: rigid
  places: [{place: 1, pan_height: 0.3762, back_x: -0.1193, width: 0.5, pan_depth: 0.55, back_height: 0.8}]
surfaces:
  - {name: floor, kind: floor, corners: [[-0.5, -0.6, -0.0312], [1.5, -0.6, -0.0312], [1.5, 0.6, -0.0312]]}
contacts:
  - {name: pan, bodies: [occ.lower_torso, occ.hip_left, occ.hip_right, occ.thigh_left, occ.thigh_right], surface: seat_pan_1,
     law: {type: exponential, A: 200, b: 40, C0: 500}}
  - {name: floor, bodies: [occ.foot_left, occ.foot_right], surface: floor, law: {type: exponential, A: 500, b: 100, C0: 500}}
pulse:
  acceleration:
    z: {x: [)" + x + "], y: [" + y + R"(]}
solver: {t_end: 0.25, integrator: rk4, dt: 5e-5}
output: {channel_interval: 5e-5, print_interval: 0.05, frames: false, animation: false, report: false}
criteria:
  regulation: none
  requirements:
    - {criterion: dri}
)";
}

class SeatPanDri : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("seatsim_seat_pan_dri_" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "deck.yaml") << half_sine_deck();
    run_ = new CommandResult(run_seatsim("--quiet run " + quoted((*dir_ / "deck.yaml").string()) + " -o " +
                                         quoted((*dir_ / "out").string())));
    if (fs::exists(*dir_ / "out" / "recording.json")) rec_ = new sim::Recording(sim::read_recording(*dir_ / "out"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
    delete rec_;
  }
  void SetUp() override {
    ASSERT_EQ(run_->exit_code, 0) << run_->output;
    ASSERT_NE(rec_, nullptr);
  }
  static const sim::Channel& channel(const std::string& name) {
    const sim::Channel* c = rec_->find(name);
    if (!c) throw std::runtime_error("no channel " + name);
    return *c;
  }
  static const sim::CriterionResult& run_dri() {
    for (const sim::CriterionResult& c : rec_->criteria)
      if (c.occupant == "occ" && c.id == "dri") return c;
    throw std::runtime_error("no dri");
  }
  static fs::path* dir_;
  static CommandResult* run_;
  static sim::Recording* rec_;
};
fs::path* SeatPanDri::dir_ = nullptr;
CommandResult* SeatPanDri::run_ = nullptr;
sim::Recording* SeatPanDri::rec_ = nullptr;

// A rigid pan is carried by the sled, which does not rotate here: its acceleration is the
// sled's, which is the tabulated pulse at the samples (round-off only).
TEST_F(SeatPanDri, ARigidPanAcceleratesWithTheSled) {
  const sim::Channel& z = channel("occ.seat_pan.accel.z");
  const sim::Channel& sled = channel("sled.accel.z");
  ASSERT_EQ(z.values.size(), rec_->time.size());
  for (size_t k = 0; k < z.values.size(); ++k) {
    ASSERT_EQ(z.values[k], sled.values[k]) << k;
    const double t = rec_->time[k];
    ASSERT_NEAR(z.values[k], t <= kT ? kA * std::sin(sim::kPi * t / kT) : 0.0, 1e-9 * kA) << t;
  }
  for (const char* axis : {"x", "y"})
    for (double v : channel(std::string("occ.seat_pan.accel.") + axis).values) ASSERT_EQ(v, 0.0) << axis;
}

// SOM-TA eq. 104 on the channel is the closed form of the half-sine. The only error is the
// linear interpolation of the sine between samples, (Ω Δt)²/12 = 2.1e-7 relative at Ω = π/T,
// Δt = 50 µs.
TEST_F(SeatPanDri, TheChannelsDriIsTheClosedForm) {
  const sim::DriModel m;
  const dri_test::Peak want = dri_test::half_sine_dri(kA, kT, m);
  const sim::DriResult got = sim::dri(rec_->time, channel("occ.seat_pan.accel.z").values, m);
  EXPECT_NEAR(got.compression.value / want.dri, 1.0, 1e-6) << want.dri;
  EXPECT_NEAR(got.compression.t_start, want.time, 1e-5);
  // The run judges the seat pan at CFC 60 (SAE J211): the filter passes a 0.1 s half-sine (5 Hz)
  // nearly whole; measured 2.8e-6 below the closed form (20.058445 against 20.058501).
  EXPECT_NEAR(run_dri().value / want.dri, 1.0, 1e-5);
}

// The DRI the run reports, as its verdict and as its criterion, is what `seatsim criteria`
// computes on the run's own seat-pan channel file (10 significant digits: 1e-8 relative).
TEST_F(SeatPanDri, TheRunsDriIsWhatSeatsimCriteriaComputesFromItsChannelFile) {
  const CommandResult c = run_seatsim("criteria " + quoted((*dir_ / "out" / "channels" / "occ_accel.csv").string()) + " --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const nlohmann::json j = nlohmann::json::parse(c.output);
  const nlohmann::json* dri = nullptr;
  for (const nlohmann::json& x : j["criteria"])
    if (x["id"] == "dri" && x["occupant"] == "occ") dri = &x;
  ASSERT_NE(dri, nullptr) << c.output;
  EXPECT_EQ((*dri)["channel"], "occ.seat_pan.accel.z");
  EXPECT_NEAR((*dri)["value"].get<double>() / run_dri().value, 1.0, 1e-8);
  EXPECT_TRUE((*dri)["pass"].is_null());  // no limit: reported, not passed
  std::ifstream in(*dir_ / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["verdicts"].size(), 1u);
  EXPECT_EQ(s["verdicts"][0]["id"], "occ.dri");
  EXPECT_EQ(s["verdicts"][0]["status"], "reported");
  EXPECT_EQ(s["verdicts"][0]["value"].get<double>(), run_dri().value);
  EXPECT_EQ(s["verdict"], "reported");  // nothing with a limit was judged: not a pass
}

}  // namespace
