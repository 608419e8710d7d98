// Tests sim/criteria/evaluate_criteria.cpp and regulation.cpp: a mapped Recording yields the
// criteria with the selected regulation's limits.
#include "sim/criteria/evaluate_criteria.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/units.h"
#include "sim/criteria/hic.h"

namespace sim {
namespace {

// A channel of `rec` sampled from f(t) on rec.time.
template <class F>
void add_curve(Recording& rec, const std::string& name, F f, const std::string& unit = "x") {
  const size_t i = rec.add_channel(name, unit, "test", "x");
  for (double t : rec.time) rec.channels[i].values.push_back(f(t));
}

constexpr double g = kStandardGravity;

const CriterionResult& find(const std::vector<CriterionResult>& rs, const std::string& occ, const std::string& id) {
  for (const CriterionResult& r : rs)
    if (r.occupant == occ && r.id == id) return r;
  throw std::runtime_error("no criterion " + id);
}

// 0.2 s at 10 kHz: head half-sine 60 g / 30 ms on x, lumbar compression ramp, femur, two straps.
Recording make_recording() {
  Recording rec;
  const size_t n = 2001;
  for (size_t k = 0; k < n; ++k) rec.time.push_back(static_cast<double>(k) * 1e-4);
  const auto add = [&](const std::string& name, const std::string& unit, auto f) { add_curve(rec, name, f, unit); };
  auto half_sine = [](double t, double t0, double d, double peak) {
    return (t >= t0 && t <= t0 + d) ? peak * std::sin(kPi * (t - t0) / d) : 0.0;
  };
  add("c.head.accel.x", "m/s^2", [&](double t) { return half_sine(t, 0.05, 0.03, 60 * g); });
  add("c.head.accel.z", "m/s^2", [&](double) { return 0.0; });
  add("c.lumbar.force.z", "N", [&](double t) { return -half_sine(t, 0.04, 0.06, 7000.0); });  // compression
  add("c.femur_l.force.z", "N", [&](double t) { return -half_sine(t, 0.04, 0.06, 3000.0); });
  add("c.strap.l", "N", [&](double t) { return half_sine(t, 0.03, 0.08, 4000.0); });
  add("c.strap.r", "N", [&](double t) { return half_sine(t, 0.03, 0.08, 3000.0); });
  add("seat.leg.fl.z", "N", [&](double t) { return half_sine(t, 0.03, 0.08, -12000.0); });
  return rec;
}

CriteriaMapping make_mapping() {
  CriteriaMapping m;
  m.roles = {
      {"c.head.accel.x", "c", Body::Head, Kind::Acceleration, Axis::X, "", std::nullopt, false, 1.0},
      {"c.head.accel.z", "c", Body::Head, Kind::Acceleration, Axis::Z, "", std::nullopt, false, 1.0},
      {"c.lumbar.force.z", "c", Body::Lumbar, Kind::Force, Axis::Z, "", std::nullopt, false, 1.0},
      {"c.femur_l.force.z", "c", Body::FemurLeft, Kind::Force, Axis::Z, "", std::nullopt, false, 1.0},
      {"c.strap.l", "c", Body::UpperTorsoStrap, Kind::Force, Axis::Resultant, "left", std::nullopt, false, 1.0},
      {"c.strap.r", "c", Body::UpperTorsoStrap, Kind::Force, Axis::Resultant, "right", std::nullopt, false, 1.0},
      {"seat.leg.fl.z", "", Body::SeatLeg, Kind::Force, Axis::Z, "front_left", std::nullopt, false, 1.0},
  };
  return m;
}

TEST(EvaluateCriteria, Part25LimitsAndVerdicts) {
  Recording rec = make_recording();
  evaluate_criteria(rec, make_mapping(), find_regulation("14 CFR 25.562"));
  const auto& rs = rec.criteria;
  const CriterionResult& lumbar = find(rs, "c", "lumbar_load");
  EXPECT_NEAR(*lumbar.limit, 1500.0 * kPoundForce, 1e-9);
  // CFC 600 of a 60 ms half-sine changes its 7000 N peak by far less than 0.1 %.
  EXPECT_NEAR(lumbar.value, 7000.0, 7.0);
  EXPECT_FALSE(lumbar.pass());
  EXPECT_EQ(lumbar.regulation, "14 CFR 25.562(c)(2)");
  const CriterionResult& femur = find(rs, "c", "femur_left");
  EXPECT_TRUE(femur.pass());
  EXPECT_NEAR(*femur.limit, 2250.0 * kPoundForce, 1e-9);
  const CriterionResult& h = find(rs, "c", "hic");
  EXPECT_TRUE(h.limit.has_value());
  // Each criterion names the class its input was filtered at (SAE J211: head 1000, lumbar 600).
  EXPECT_EQ(h.cfc, std::optional<int>(1000));
  EXPECT_EQ(lumbar.cfc, std::optional<int>(600));
  EXPECT_GT(h.value, 0.0);
  EXPECT_FALSE(find(rs, "c", "hic15").limit.has_value());  // Part 25 limits the unlimited HIC only
  // Dual straps: the total is limited (2,000 lb), not each strap.
  const CriterionResult& total = find(rs, "c", "upper_torso_strap_total");
  EXPECT_NEAR(total.value, 7000.0, 7.0);
  EXPECT_NEAR(*total.limit, 2000.0 * kPoundForce, 1e-9);
  EXPECT_FALSE(find(rs, "c", "upper_torso_strap_left").limit.has_value());
  EXPECT_NEAR(find(rs, "", "seat_leg_front_left").value, 12000.0, 12.0);
}

TEST(EvaluateCriteria, Fmvss208AndMissingChannel) {
  Recording rec = make_recording();
  evaluate_criteria(rec, make_mapping(), find_regulation("fmvss208"));
  EXPECT_NEAR(*find(rec.criteria, "c", "hic15").limit, 700.0, 0.0);
  CriteriaMapping bad = make_mapping();
  bad.roles[0].channel = "nope";
  EXPECT_THROW(evaluate_criteria(rec, bad, find_regulation("none")), std::invalid_argument);
}

// 25.562(c)(3), (c)(4): the least margin while the belt is taut, at the time it happened. The
// strap's margin dips to −5 mm at 60 ms, loaded; its deeper −20 mm at 120 ms comes when the strap
// is slack (its modelled path is not where the webbing lies) and judges nothing. A lap belt that
// is never loaded is judged where it was worn at the start.
TEST(EvaluateCriteria, BeltPositionIsJudgedWhileTheBeltIsTaut) {
  Recording rec;
  for (int k = 0; k <= 200; ++k) rec.time.push_back(k * 1e-3);
  const auto add = [&](const std::string& name, auto f) { add_curve(rec, name, f); };
  add("strap.force", [](double t) { return t < 0.1 ? 1000.0 : 0.0; });
  add("strap.margin", [](double t) { return t < 0.1 ? 0.03 - 0.035 * std::exp(-std::pow((t - 0.06) / 0.01, 2)) : -0.02; });
  add("lap.force", [](double) { return 0.0; });
  add("lap.margin", [](double t) { return 0.04 - 0.1 * t; });
  CriteriaMapping map;
  auto position = [](std::string ch, Body b, std::string inst) {
    return ChannelRole{std::move(ch), "c", b, Kind::Position, Axis::Resultant, std::move(inst), std::nullopt, true, 1.0};
  };
  map.roles = {{"strap.force", "c", Body::UpperTorsoStrap, Kind::Force, Axis::Resultant, "h.left", std::nullopt, false, 1.0},
               position("strap.margin", Body::UpperTorsoStrap, "h.left"),
               {"lap.force", "c", Body::LapBelt, Kind::Force, Axis::Resultant, "h", std::nullopt, false, 1.0},
               position("lap.margin", Body::LapBelt, "h")};
  evaluate_criteria(rec, map, find_regulation("14cfr25.562"));
  const CriterionResult& strap = find(rec.criteria, "c", "upper_torso_strap_on_shoulder");
  EXPECT_NEAR(strap.value, -0.005, 1e-12);
  EXPECT_NEAR(strap.t_start, 0.06, 1e-12);
  EXPECT_FALSE(strap.limit.has_value());  // the requirement judges it (judge_requirements_test.cpp)
  const CriterionResult& lap = find(rec.criteria, "c", "lap_belt_on_pelvis");
  EXPECT_NEAR(lap.value, 0.04, 1e-12);
  EXPECT_FALSE(lap.cfc.has_value());  // geometric: used as recorded
  EXPECT_EQ(lap.t_start, 0.0);
}

// Issue 18: a lap belt beside a three-point belt whose lap stub never carries load listed "Lap
// belt tension (peak)" twice, once at 0 kN. The never-loaded part is left out of the tension and
// of the position check (its margin, −0.5 m, is not the belt that holds the occupant); two
// loaded lap belts are both kept, each named.
TEST(EvaluateCriteria, EachLoadedLapBeltOnceAndNamed) {
  Recording rec;
  for (int k = 0; k <= 100; ++k) rec.time.push_back(k * 1e-3);
  const auto add = [&](const std::string& name, auto f) { add_curve(rec, name, f); };
  add("lap.force", [](double t) { return 20000.0 * std::sin(kPi * t / 0.1); });
  add("lap.margin", [](double) { return 0.01; });
  add("stub.force", [](double) { return 0.0; });
  add("stub.margin", [](double) { return -0.5; });
  auto role = [](std::string ch, Kind kind, std::string inst) {
    return ChannelRole{std::move(ch), "c", Body::LapBelt, kind, Axis::Resultant, std::move(inst), std::nullopt, true, 1.0};
  };
  CriteriaMapping map;
  map.roles = {role("lap.force", Kind::Force, "lap"), role("lap.margin", Kind::Position, "lap"),
               role("stub.force", Kind::Force, "shoulder"), role("stub.margin", Kind::Position, "shoulder")};
  evaluate_criteria(rec, map, find_regulation("14cfr25.562"));
  int lap_rows = 0;
  for (const CriterionResult& c : rec.criteria) lap_rows += c.id.rfind("lap_belt", 0) == 0 && c.id != "lap_belt_on_pelvis";
  EXPECT_EQ(lap_rows, 1);
  EXPECT_NEAR(find(rec.criteria, "c", "lap_belt").value, 20000.0, 1e-6);
  EXPECT_EQ(find(rec.criteria, "c", "lap_belt").label, "Lap belt tension (peak)");
  EXPECT_NEAR(find(rec.criteria, "c", "lap_belt_on_pelvis").value, 0.01, 1e-12);
  // Both loaded: both kept, named by their belts.
  rec.channels[2].values.assign(rec.time.size(), 100.0);
  evaluate_criteria(rec, map, find_regulation("14cfr25.562"));
  EXPECT_EQ(find(rec.criteria, "c", "lap_belt_lap").label, "Lap belt tension (peak), belt lap");
  EXPECT_NEAR(find(rec.criteria, "c", "lap_belt_shoulder").value, 100.0, 1e-9);
  EXPECT_NEAR(find(rec.criteria, "c", "lap_belt_on_pelvis").value, -0.5, 1e-12);
}

// HIC where the head strikes structure (25.562(c)(5), AC 25.562-1B): over the contact only. The
// head swings through 80 g for 20 ms in free flight (no contact), then strikes a seat back: 50 g
// for 15 ms while the contact force is on. The HIC is the strike's, with its interval in the label;
// without the contact channel it is the whole record's, the free-flight pulse's.
TEST(EvaluateCriteria, HicOfAHeadStrikeUsesOnlyTheContactInterval) {
  Recording rec;
  for (int k = 0; k <= 2000; ++k) rec.time.push_back(k * 1e-4);
  auto half_sine = [](double t, double t0, double d, double peak) {
    return (t >= t0 && t <= t0 + d) ? peak * std::sin(kPi * (t - t0) / d) : 0.0;
  };
  const auto add = [&](const std::string& name, auto f) { add_curve(rec, name, f); };
  add("h.accel.res", [&](double t) { return half_sine(t, 0.02, 0.02, 80 * g) + half_sine(t, 0.1, 0.015, 50 * g); });
  add("h.contact.force", [&](double t) { return t > 0.1 && t < 0.115 ? 3000.0 : 0.0; });
  CriteriaMapping map;
  map.roles = {{"h.accel.res", "c", Body::Head, Kind::Acceleration, Axis::Resultant, "", std::nullopt, true, 1.0},
               {"h.contact.force", "c", Body::Head, Kind::Force, Axis::Resultant, "seat_back", std::nullopt, true, 1.0}};
  evaluate_criteria(rec, map, find_regulation("14cfr25.562"));
  const CriterionResult strike = find(rec.criteria, "c", "hic");  // a copy: rec.criteria is evaluated again below
  std::vector<double> t_strike, a_strike;  // the strike alone
  for (size_t k = 0; k < rec.time.size(); ++k)
    if (rec.time[k] >= 0.1 - 1e-12 && rec.time[k] <= 0.115 + 1e-12)
      t_strike.push_back(rec.time[k]), a_strike.push_back(rec.channels[0].values[k]);
  EXPECT_NEAR(strike.value, hic(t_strike, a_strike).value, 1e-9 * strike.value);
  EXPECT_GE(strike.t_start, 0.1 - 1e-12);
  EXPECT_LE(strike.t_end, 0.115 + 1e-12);
  EXPECT_EQ(strike.label, "HIC over the head contact, 100.0 to 115.0 ms");
  // FMVSS 208 takes the whole record, contact or none.
  evaluate_criteria(rec, map, find_regulation("fmvss208"));
  EXPECT_EQ(find(rec.criteria, "c", "hic").label, "HIC (unlimited window)");
  map.roles.pop_back();
  evaluate_criteria(rec, map, find_regulation("14cfr25.562"));
  const CriterionResult& whole = find(rec.criteria, "c", "hic");
  EXPECT_GT(whole.value, 2.0 * strike.value);  // the 80 g swing, which struck nothing
  EXPECT_LT(whole.t_end, 0.05);
}

TEST(Regulation, NamesAndAliases) {
  EXPECT_EQ(find_regulation("FAR25").name, "14cfr25.562");
  EXPECT_EQ(find_regulation("29.562").name, "14cfr29.562");
  EXPECT_EQ(find_regulation("MIL-S-85510").name, "mil-s-85510");
  EXPECT_NEAR(find_regulation("mil-s-58095a").find("lumbar_load")->limit.value(), 6670.0, 0.0);
  try {
    find_regulation("part 99");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fmvss208"), std::string::npos);  // lists the known names
  }
}

}  // namespace
}  // namespace sim
