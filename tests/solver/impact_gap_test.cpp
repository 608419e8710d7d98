// Tests the impact-prediction channels of sim/solver/recorder.cpp (<contact>.gap, .gap_rate) on a
// head flung in free flight at an inclined seat back (SOM-TA 4.4.1): before contact the gap is
// the analytic ballistic one, it crosses zero at the recorded impact time, and its rate there is
// minus the recorded approach speed. A floor with a finite edge the head flies past checks what a
// sample holds out of range (NaN), through the CSV files and the report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/core/units.h"
#include "sim/io/recording_io.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Vector3d;

// The seat back (ground-fixed, normal toward the occupant and slightly down) and the floor (its
// front edge at x = 0.3 m, which the head passes at ~75 ms). A side wall far off, without
// predict_impact, must get no gap channels. Out of range at first, then in range, then out again:
// a ceiling strip over x ∈ [0.4, 0.6] m; never in range: a floor patch at x ∈ [5, 6] m. A soft linear law: the bounce after contact is not
// under test, and a soft law keeps the contact's effect on the step that finds it small (below).
const char* kDeck = R"(title: impact gap
units: SI
environment: {gravity: 9.80665}
occupants:
  - name: ball
    model:
      name: flying-head
      units: SI
      segments:
        - {name: head, parent: ~, mass: 4.5, inertia: [0.02, 0.025, 0.015],
           ellipsoids: [{name: head, semi_axes: [0.12, 0.071, 0.09]}]}
      accelerometers: [{name: head, segment: head}]
    position: {pelvis: [0, 0.05, 1.0], orientation: [15 deg, 20 deg, -10 deg], velocity: [4, 0, 1.5]}
    seating: {method: none}
surfaces:
  - {name: seat_back, kind: seat_in_front, attached_to: ground, corners: [[0.9, 0.4, 0.5], [0.9, -0.4, 0.5], [0.7, -0.4, 1.5]]}
  - {name: floor, kind: floor, attached_to: ground, corners: [[-0.5, -1, 0], [0.3, -1, 0], [0.3, 1, 0]]}
  - {name: wall, kind: plane, attached_to: ground, corners: [[0, 3, 0], [1, 3, 0], [1, 3, 2]]}
  - {name: ceiling, kind: plane, attached_to: ground, corners: [[0.4, 1, 2.5], [0.6, 1, 2.5], [0.6, -1, 2.5]]}
  - {name: patch, kind: plane, attached_to: ground, corners: [[5, -1, 0], [6, -1, 0], [6, 1, 0]]}
contacts:
  - {name: head_seat_back, bodies: [ball.head], surface: seat_back, law: {type: linear, stiffness: 1e4}, predict_impact: true}
  - {name: head_floor, bodies: [ball.head], surface: floor, law: {type: linear, stiffness: 1e4}, predict_impact: true}
  - {name: head_wall, bodies: [ball.head], surface: wall, law: {type: linear, stiffness: 1e4}}
  - {name: head_ceiling, bodies: [ball.head], surface: ceiling, law: {type: linear, stiffness: 1e4}, predict_impact: true}
  - {name: head_patch, bodies: [ball.head], surface: patch, law: {type: linear, stiffness: 1e4}, predict_impact: true}
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.2, integrator: rk4, dt: 1e-4}
output: {channel_interval: 1e-3, print_interval: 0.05, frames: false, animation: false, report: REPORT}
criteria: {regulation: none}
)";

std::string deck(bool report) {
  std::string text = kDeck;
  text.replace(text.find("REPORT"), 6, report ? "true" : "false");
  return text;
}

// Unit normal (P2 − P1) × (P3 − P2) of a deck rectangle.
Vector3d normal(const Vector3d& p1, const Vector3d& p2, const Vector3d& p3) { return (p2 - p1).cross(p3 - p2).normalized(); }

// The point of an ellipsoid farthest along the unit direction d: c + R A² Rᵀ d / |A Rᵀ d|.
Vector3d support_point(const sim::SnapEllipsoid& e, const Vector3d& d) {
  const Vector3d a2 = e.semi_axes.cwiseProduct(e.semi_axes);
  const Vector3d d_E = e.R_WE.transpose() * d;
  return e.p_WE + e.R_WE * a2.cwiseProduct(d_E) / (e.semi_axes.cwiseProduct(d_E)).norm();
}

// The head in free flight: its centre p0 + v0 t + ½ g t², no rotation (it starts at rest in
// rotation and nothing else acts before contact). Against a plane (n, P) the gap is
// g(t) = n·(p(t) − P) − h with h the support distance along −n, a constant.
struct Flight {
  sim::SnapEllipsoid head0;
  Vector3d v0{4, 0, 1.5}, g{0, 0, -sim::kStandardGravity};
  Vector3d centre(double t) const { return head0.p_WE + v0 * t + 0.5 * g * t * t; }
  double gap(const Vector3d& n, const Vector3d& P, double t) const {
    return n.dot(centre(t) - P) - (support_point(head0, -n) - head0.p_WE).dot(-n);
  }
  double gap_rate(const Vector3d& n, double t) const { return n.dot(v0 + g * t); }
  // The first root of the quadratic gap.
  double hit_time(const Vector3d& n, const Vector3d& P) const {
    const double a = 0.5 * n.dot(g), b = n.dot(v0), c = gap(n, P, 0.0);
    return (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  }
};

class ImpactGap : public testing::Test {
 protected:
  static void SetUpTestSuite() { rec_ = new sim::Recording(run_deck_text("impact_gap", deck(false))); }
  static void TearDownTestSuite() { delete rec_; }
  static const sim::Recording& rec() { return *rec_; }
  static Flight flight() {
    EXPECT_TRUE(rec().snapshots.front().R_WS.isIdentity(0.0));  // the deck's S is W here
    EXPECT_EQ(rec().snapshots.front().p_WS, Vector3d::Zero());
    return {rec().snapshots.front().ellipsoids.at(0)};
  }
  static sim::Recording* rec_;
};
sim::Recording* ImpactGap::rec_ = nullptr;

const Vector3d kBackP1(0.9, 0.4, 0.5), kBackP2(0.9, -0.4, 0.5), kBackP3(0.7, -0.4, 1.5);

TEST_F(ImpactGap, SeatBackGapFollowsTheBallisticFlightAndCrossesZeroAtTheImpact) {
  ASSERT_FALSE(rec().facts.diverged) << rec().facts.divergence_message;
  const Flight f = flight();
  const Vector3d n = normal(kBackP1, kBackP2, kBackP3);
  ASSERT_LT(n.x(), 0.0);
  ASSERT_LT(n.z(), 0.0);  // gravity acts along the normal: the ½at² term is in the gap
  const sim::Channel& gap = channel(rec(), "ball.contact.head_seat_back.gap");
  const sim::Channel& rate = channel(rec(), "ball.contact.head_seat_back.gap_rate");
  const sim::Channel& penetration = channel(rec(), "ball.contact.head_seat_back.penetration");
  EXPECT_EQ(gap.unit, "m");
  EXPECT_EQ(rate.unit, "m/s");
  ASSERT_EQ(rec().facts.impacts.size(), 1u);  // the floor and the wall are never touched
  const sim::RunFacts::Impact& hit = rec().facts.impacts[0];
  EXPECT_EQ(hit.contact, "head_seat_back");

  // Free flight to the impact: RK4 integrates the constant acceleration exactly, so the error is
  // the round-off of ~1,500 steps on metres (~1e-13 m, ~1e-13 m/s); 1e-9 still sees a 1e-7 g error.
  const double t_hit = f.hit_time(n, kBackP1);
  ASSERT_GT(t_hit, 0.1);
  ASSERT_LT(t_hit, 0.19);
  size_t k_last = 0;  // the last sample before contact
  for (size_t k = 0; k < rec().time.size() && rec().time[k] < t_hit; ++k) {
    const double t = rec().time[k];
    ASSERT_NEAR(gap.values[k], f.gap(n, kBackP1, t), 1e-9) << "t = " << t;
    ASSERT_NEAR(rate.values[k], f.gap_rate(n, t), 1e-9) << "t = " << t;
    ASSERT_GT(gap.values[k], 0.0);
    EXPECT_EQ(penetration.values[k], 0.0);
    k_last = k;
  }
  ASSERT_GT(k_last, 10u);
  ASSERT_LT(k_last + 1, rec().time.size());

  // The recorded impact: the tracker's Hermite root from the ends of the 0.1 ms step that closes
  // the gap. The soft law (k = 1e4 N/m on 4.5 kg) acts only during the part τ ≤ 0.1 ms of that
  // step after contact, on δ ≤ |ġ|τ (|ġ| ≈ 4 m/s): it changes the step-end rate by at most
  // k|ġ|τ²/(2m) ≈ 4.4e-5 m/s and the gap by k|ġ|τ³/(6m) ≈ 1.5e-9 m. Through the Hermite basis
  // (|H11| ≤ 4/27 τ, |H01'| ≤ 1.5/τ) the root moves ≤ (1.5e-9 + 0.15·τ·4.4e-5)/|ġ| ≈ 6e-10 s and
  // the speed ≤ 1.5·1.5e-9/τ + 4.4e-5 ≈ 7e-5 m/s: the tolerances are those bounds, rounded up.
  const double speed_hit = -f.gap_rate(n, t_hit);
  EXPECT_NEAR(hit.time, t_hit, 1e-9);
  EXPECT_NEAR(hit.speed, speed_hit, 1e-4);

  // The channel crosses zero within the one channel interval that holds the recorded time.
  const size_t k = k_last + 1;
  EXPECT_LT(rec().time[k_last], hit.time);
  EXPECT_GE(rec().time[k], hit.time);
  EXPECT_LE(rec().time[k] - rec().time[k_last], 1e-3 + 1e-12);
  EXPECT_LE(gap.values[k], 0.0);
  EXPECT_GT(penetration.values[k], 0.0);
  EXPECT_DOUBLE_EQ(gap.values[k], -penetration.values[k]);  // the same δ, signed the other way
  // ġ is linear in t in free flight: the last two samples before contact, extrapolated to the
  // recorded time, give the rate there (exact but for round-off, ~1e-12 m/s over 1 ms), which is
  // minus the recorded approach speed (to the tracker's bound above).
  const double t0 = rec().time[k_last - 1], t1 = rec().time[k_last];
  const double r0 = rate.values[k_last - 1], r1 = rate.values[k_last];
  const double rate_at_hit = r1 + (r1 - r0) / (t1 - t0) * (hit.time - t1);
  EXPECT_NEAR(rate_at_hit, -speed_hit, 1e-9);
  EXPECT_NEAR(rate_at_hit, -hit.speed, 1e-4);
  EXPECT_LT(rate_at_hit, -3.0);  // approaching

  // No predict_impact, no gap channels.
  EXPECT_EQ(rec().find("ball.contact.head_wall.gap"), nullptr);
  EXPECT_EQ(rec().find("ball.contact.head_wall.gap_rate"), nullptr);
  EXPECT_NE(rec().find("ball.contact.head_wall.force"), nullptr);
}

// Past the floor's front edge the head has no closest point on it: NaN, not a distance to an
// infinite plane. In range, the gap is the height of its lowest point (n = z, n·g = −g).
TEST_F(ImpactGap, OutOfRangeSamplesAreNaN) {
  const Flight f = flight();
  const sim::Channel& gap = channel(rec(), "ball.contact.head_floor.gap");
  const sim::Channel& rate = channel(rec(), "ball.contact.head_floor.gap_rate");
  const Vector3d up = Vector3d::UnitZ();
  int in = 0, out = 0;
  for (size_t k = 0; k < rec().time.size(); ++k) {
    const double t = rec().time[k];
    if (t >= rec().facts.impacts.at(0).time) break;  // the bounce turns the head
    // The lowest point moves with the centre (pure translation); 1 mm from the edge either way
    // is far beyond round-off and the plane's edge tolerance.
    const double x_low = support_point(f.head0, -up).x() + f.v0.x() * t;
    if (x_low < 0.3 - 1e-3) {
      ASSERT_NEAR(gap.values[k], f.gap(up, Vector3d::Zero(), t), 1e-9) << "t = " << t;  // as above
      ASSERT_NEAR(rate.values[k], f.gap_rate(up, t), 1e-9) << "t = " << t;
      ++in;
    } else if (x_low > 0.3 + 1e-3) {
      ASSERT_TRUE(std::isnan(gap.values[k])) << "t = " << t;
      ASSERT_TRUE(std::isnan(rate.values[k])) << "t = " << t;
      ++out;
    }
  }
  EXPECT_GT(in, 50);   // ~75 samples before the edge
  EXPECT_GT(out, 50);  // and ~80 after it
  // The ceiling strip: out of range first (the report test needs a channel that starts with NaN),
  // in range over it (the head centre at x ∈ [0.4, 0.6] m around t ≈ 0.1 to 0.15 s), the patch never.
  const sim::Channel& ceiling = channel(rec(), "ball.contact.head_ceiling.gap");
  EXPECT_TRUE(std::isnan(ceiling.values.front()));
  EXPECT_TRUE(std::any_of(ceiling.values.begin(), ceiling.values.end(), [](double v) { return v > 0.0; }));
  for (double v : channel(rec(), "ball.contact.head_patch.gap_rate").values) EXPECT_TRUE(std::isnan(v));

  // The CSV files keep NaN as "nan" and read it back as NaN; the finite samples keep their 10
  // significant digits (relative 5e-10).
  const fs::path dir = fresh_dir("impact_gap_csv");
  sim::write_recording(rec(), dir);
  EXPECT_NE(read_text(dir / "channels" / "ball_contacts.csv").find(",nan"), std::string::npos);
  const sim::Recording back = sim::read_recording(dir);
  const sim::Channel& gap_back = channel(back, "ball.contact.head_floor.gap");
  ASSERT_EQ(gap_back.values.size(), gap.values.size());
  for (size_t k = 0; k < gap.values.size(); ++k) {
    if (std::isnan(gap.values[k])) EXPECT_TRUE(std::isnan(gap_back.values[k])) << k;
    else EXPECT_NEAR(gap_back.values[k], gap.values[k], 5e-10 * std::abs(gap.values[k]) + 1e-300) << k;
  }
}

// The report lists the gap channels with their peaks over the samples that have a value: NaN is
// neither a minimum nor a maximum, and never printed.
TEST(ImpactGapReport, PeaksSkipNaN) {
  const fs::path dir = fresh_dir("impact_gap_report");
  const fs::path file = write_text(dir / "impact_gap.yaml", deck(true));
  const fs::path out = dir / "out";
  const ExeResult r = run_seatsim("run \"" + file.string() + "\" -o \"" + out.string() + "\"", dir / "run.log");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(out / "report.html");
  // The "Other channels" row of a channel: name, group, minimum, maximum.
  auto row = [&](const std::string& name) {
    const size_t at = html.find(">" + name + "<");
    return at == std::string::npos ? std::string() : html.substr(at, html.find("</tr>", at) - at);
  };
  // Values before the floor's edge; NaN first, values over the ceiling strip, NaN again; never a value.
  for (const std::string name : {"ball.contact.head_floor.gap", "ball.contact.head_ceiling.gap", "ball.contact.head_ceiling.gap_rate"}) {
    const std::string cells = row(name);
    ASSERT_FALSE(cells.empty()) << name;
    EXPECT_EQ(cells.find("NaN"), std::string::npos) << cells;
    EXPECT_EQ(cells.find("—"), std::string::npos) << cells;
  }
  const std::string never = row("ball.contact.head_patch.gap");
  ASSERT_FALSE(never.empty());
  EXPECT_EQ(never.find("NaN"), std::string::npos) << never;
  EXPECT_NE(never.find("—"), std::string::npos) << never;
  EXPECT_EQ(html.find("NaN"), std::string::npos);
}

}  // namespace
