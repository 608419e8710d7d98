// The seat in front (environment.seat_in_front; sim/solver/seat_in_front.h, break_over.h): a head
// flung ballistically at the back in front is predicted to hit it when and as fast as its analytic
// flight says, its HIC is taken over the contact only, a back that breaks over holds its
// break-over moment, and a seat in front without a pitch is refused naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/core/units.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/criteria/evaluate_criteria.h"
#include "sim/criteria/hic.h"
#include "sim/solver/criteria_roles.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Vector3d;

// The back in front pivots 0.8 m ahead of this row's pivot (0, 0, 0.45), leans 16° aft, 0.72 m
// long; its rear face is 0.05 m aft of the pivot line, the tray table from 0.23 to 0.51 m along it.
// A head flies at it from 0.6 m away at 5 m/s, rising 0.8 m/s under gravity; the sled stands still
// (S = W). A soft linear law, as in impact_gap_test.cpp, for the same bound on the step that finds
// the contact.
const char* kDeck = R"(title: seat in front
units: SI
environment:
  gravity: 9.80665
  seat_in_front:
    pitch: 0.8
    pivot: [0, 0, 0.45]
    back_angle: 16 deg
    back_height: 0.72
    rear_offset: 0.05
    tray_bottom: 0.23
    tray_top: 0.51
    law: {type: linear, stiffness: STIFFNESS}
    BREAK
occupants:
  - name: ball
    model:
      name: flying-head
      units: SI
      segments:
        - {name: head, parent: ~, mass: 4.5, inertia: [0.02, 0.025, 0.015],
           ellipsoids: [{name: head, semi_axes: [0.10, 0.071, 0.09]}]}
      accelerometers: [{name: head, segment: head}]
    position: {pelvis: [0.05, 0.03, 1.02], orientation: [15 deg, 20 deg, -10 deg], velocity: [5, 0, 0.8]}
    seating: {method: none}
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: T_END, integrator: rk4, dt: 1e-4}
output: {channel_interval: 1e-4, print_interval: 0.05, frames: false, animation: false, report: false}
criteria: {regulation: far25.562}
)";

// stiffness: 1e4 N/m for the prediction's bounds; 1e5 N/m stops the head within 34 mm
// (v √(m/k) at 4.8 m/s), well inside its 0.1 m semi-axis, for the strike's HIC and the break-over.
std::string deck(const std::string& break_over = "", const std::string& t_end = "0.16", const std::string& stiffness = "1e4") {
  std::string text = kDeck;
  text.replace(text.find("STIFFNESS"), 9, stiffness);
  text.replace(text.find("BREAK"), 5, break_over);
  text.replace(text.find("T_END"), 5, t_end);
  return text;
}

// The point of an ellipsoid farthest along the unit direction d.
Vector3d support_point(const sim::SnapEllipsoid& e, const Vector3d& d) {
  const Vector3d a2 = e.semi_axes.cwiseProduct(e.semi_axes);
  const Vector3d d_E = e.R_WE.transpose() * d;
  return e.p_WE + e.R_WE * a2.cwiseProduct(d_E) / (e.semi_axes.cwiseProduct(d_E)).norm();
}

// The upper back's rear face: normal n aft and down (cos, sin of 16°), through the pivot ahead
// moved 0.05 m along n.
const double kBeta = 16.0 * sim::kPi / 180.0;
const Vector3d kN(-std::cos(kBeta), 0, -std::sin(kBeta));
const Vector3d kFacePoint = Vector3d(0.8, 0, 0.45) + 0.05 * kN;

// Free flight: centre p0 + v0 t + ½ g t², no rotation. Gap to the plane (n, P):
// n·(p(t) − P) − h, h the ellipsoid's support distance along −n; its first root.
struct Flight {
  sim::SnapEllipsoid head0;
  Vector3d v0{5, 0, 0.8}, g{0, 0, -sim::kStandardGravity};
  Vector3d centre(double t) const { return head0.p_WE + v0 * t + 0.5 * g * t * t; }
  double gap(double t) const { return kN.dot(centre(t) - kFacePoint) - (support_point(head0, -kN) - head0.p_WE).dot(-kN); }
  double gap_rate(double t) const { return kN.dot(v0 + g * t); }
  double hit_time() const {
    const double a = 0.5 * kN.dot(g), b = kN.dot(v0), c = gap(0.0);
    return (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  }
};

TEST(SeatInFront, PredictsTheBallisticHeadsFirstContactWithTheBackAhead) {
  const sim::Recording rec = run_deck_text("seat_in_front", deck());
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  ASSERT_TRUE(rec.snapshots.front().R_WS.isIdentity(0.0));
  const Flight f{rec.snapshots.front().ellipsoids.at(0)};
  const double t_hit = f.hit_time();
  ASSERT_GT(t_hit, 0.08);
  ASSERT_LT(t_hit, 0.15);
  // It strikes the upper back: the deepest point at the hit lies between the tray's top and the top.
  sim::SnapEllipsoid at_hit = f.head0;
  at_hit.p_WE = f.centre(t_hit);
  const double along = (support_point(at_hit, -kN) - kFacePoint).dot(Vector3d(-std::sin(kBeta), 0, std::cos(kBeta)));
  ASSERT_GT(along, 0.51 + 0.01);
  ASSERT_LT(along, 0.72 - 0.01);

  ASSERT_FALSE(rec.facts.impacts.empty());
  const sim::RunFacts::Impact& hit = rec.facts.impacts.front();  // the first in time
  EXPECT_EQ(hit.contact, "front1_upper_back");
  // The bounds of impact_gap_test.cpp (same law, mass, step and a slower approach): 6e-10 s and
  // 7e-5 m/s from the contact force in the step that closes the gap.
  EXPECT_NEAR(hit.time, t_hit, 1e-9);
  EXPECT_NEAR(hit.speed, -f.gap_rate(t_hit), 1e-4);
  // Every face of the template is watched: gap channels for each, NaN where the head is beyond a
  // face's edges (the armrest ends, far to the sides, never in range before the strike).
  // In range (not NaN) once the head's nearest point faces the upper back, up to the hit.
  const sim::Channel& gap = channel(rec, "ball.contact.head_front1_upper_back.gap");
  size_t in_range = 0;
  for (size_t k = 0; k < rec.time.size() && rec.time[k] < t_hit; ++k) {
    if (std::isnan(gap.values[k])) {
      ASSERT_EQ(in_range, 0u) << "out of range again at t = " << rec.time[k];
      continue;
    }
    ASSERT_NEAR(gap.values[k], f.gap(rec.time[k]), 1e-9) << "t = " << rec.time[k];
    ++in_range;
  }
  EXPECT_GT(in_range, 200u);
  for (const char* part : {"top", "tray_table", "lower_back", "pan_frame", "armrest_left", "armrest_right"})
    EXPECT_NO_THROW(channel(rec, std::string("ball.contact.head_front1_") + part + ".gap")) << part;
  EXPECT_TRUE(std::isnan(channel(rec, "ball.contact.head_front1_armrest_left.gap").values.front()));
}

TEST(SeatInFront, HicOfTheStrikeIsOverTheHeadContactWithTheTemplate) {
  const fs::path file = write_text(fresh_dir("seat_in_front_hic") / "deck.yaml", deck("", "0.2", "1e5"));
  const sim::solver::Model model = sim::solver::build_model(sim::load_deck(file));
  sim::Recording rec = sim::solver::simulate(model);
  sim::evaluate_criteria(rec, sim::solver::criteria_mapping(model), model.rule);
  // The samples with a head contact force on any face of the template.
  std::optional<size_t> first, last;
  for (const sim::Channel& c : rec.channels)
    if (c.name.rfind("ball.contact.head_front1_", 0) == 0 && c.name.size() > 6 &&
        c.name.compare(c.name.size() - 6, 6, ".force") == 0)
      for (size_t k = 0; k < c.values.size(); ++k)
        if (c.values[k] > 0.0) first = std::min(first.value_or(k), k), last = std::max(last.value_or(k), k);
  ASSERT_TRUE(first && last);
  ASSERT_GT(*first, 1u);
  ASSERT_LT(*last + 1, rec.time.size());  // the head bounces off before the end
  ASSERT_FALSE(rec.facts.impacts.empty());
  EXPECT_GT(rec.facts.impacts.front().time, rec.time[*first - 1]);  // the predicted hit opens the interval
  EXPECT_LE(rec.facts.impacts.front().time, rec.time[*first]);
  const size_t i0 = *first - 1, i1 = *last + 1;
  const sim::Channel& a = channel(rec, "ball.head.accel.res");
  // The head's resultant as the criteria read it: filtered at CFC 1000 (SAE J211), then cut.
  const std::vector<double> filtered = sim::cfc_filter(a.values, rec.time[1] - rec.time[0], sim::Cfc::k1000);
  const sim::WindowResult expected = sim::hic(std::span(rec.time).subspan(i0, i1 - i0 + 1),
                                              std::span(filtered).subspan(i0, i1 - i0 + 1));
  const auto it = std::find_if(rec.criteria.begin(), rec.criteria.end(),
                               [](const sim::CriterionResult& c) { return c.occupant == "ball" && c.id == "hic"; });
  ASSERT_NE(it, rec.criteria.end());
  EXPECT_EQ(it->label.rfind("HIC over the head contact", 0), 0u) << it->label;
  EXPECT_NEAR(it->value, expected.value, 1e-9 * expected.value);
  EXPECT_GE(it->t_start, rec.time[i0]);
  EXPECT_LE(it->t_end, rec.time[i1]);
  EXPECT_GT(it->value, 0.0);
}

// A back that breaks over at 40 N·m: the head's push on the upper back (lever ≈ 0.6 m) reaches it
// at ≈ 70 N, then the back turns forward holding it: at every accepted state the moment is at most
// M_b (to the bisection's 1e-9 rad × the contact's stiffness × lever², ~4e-5 N·m), it reaches M_b,
// the angle never decreases. The same strike on a back that does not yield exceeds 40 N·m several
// times over (so the hold is the hinge's doing).
TEST(SeatInFront, ABackThatBreaksOverHoldsItsMoment) {
  const double M_b = 40.0;
  const sim::Recording rec = run_deck_text("seat_in_front_break", deck("break_over_moment: 40", "0.2", "1e5"));
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const sim::Channel& moment = channel(rec, "seat_in_front.front1.moment");
  const sim::Channel& angle = channel(rec, "seat_in_front.front1.angle");
  EXPECT_EQ(moment.unit, "N*m");
  EXPECT_EQ(angle.unit, "rad");
  double peak = 0.0;
  for (size_t k = 0; k < rec.time.size(); ++k) {
    ASSERT_LE(moment.values[k], M_b + 1e-4) << "t = " << rec.time[k];
    if (k > 0) ASSERT_GE(angle.values[k], angle.values[k - 1]) << "t = " << rec.time[k];
    peak = std::max(peak, moment.values[k]);
  }
  EXPECT_GT(peak, M_b - 1e-4);
  EXPECT_GT(angle.values.back(), 0.01);

  const sim::Recording rigid = run_deck_text("seat_in_front_rigid", deck("", "0.2", "1e5"));
  EXPECT_THROW(channel(rigid, "seat_in_front.front1.moment"), std::runtime_error);  // no hinge, no channel
  double rigid_peak = 0.0;
  const sim::Channel& force = channel(rigid, "ball.contact.head_front1_upper_back.force");
  for (double f : force.values) rigid_peak = std::max(rigid_peak, f * 0.5);  // a lever of at least 0.5 m
  EXPECT_GT(rigid_peak, 3.0 * M_b);
}

TEST(SeatInFront, WithoutAPitchIsBadInputNamingTheKey) {
  std::string text = deck();
  text.erase(text.find("    pitch: 0.8\n"), std::string("    pitch: 0.8\n").size());
  const fs::path dir = fresh_dir("seat_in_front_no_pitch");
  const fs::path file = write_text(dir / "deck.yaml", text);
  const ExeResult r = run_seatsim("check \"" + file.string() + "\"", dir / "log.txt");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("environment.seat_in_front"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pitch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("deck.yaml:6:"), std::string::npos) << r.output;  // file and line of the map
}

}  // namespace
