// Tests sim/deck/load_deck.cpp: a valid deck loads into SI, includes are followed, english
// decks convert at the boundary, and the hash covers every file read.
#include "sim/deck/load_deck.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "sim/core/error.h"

namespace sim {
namespace {

const std::filesystem::path kData = std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "deck";

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("seatsim_deck_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// `deck` with its first `mark` replaced by `value`, written as `name`.
std::filesystem::path write_with(std::string deck, const std::string& mark, const std::string& value,
                                 const std::string& name) {
  deck.replace(deck.find(mark), mark.size(), value);
  return write_temp(name, deck);
}

TEST(LoadDeck, BaseDeckLoadsInSi) {
  const DeckSpec d = load_deck(kData / "base.yaml");
  EXPECT_EQ(d.title, "Deck loader base case");
  ASSERT_EQ(d.occupants.size(), 1u);
  const OccupantModelSpec& m = d.occupants[0].model;
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(m.segments[2].mass, 10 * kPoundForce / kStandardGravity);  // "10 lbf" weight at 1 g
  EXPECT_DOUBLE_EQ(d.seat.places[0].pan_angle, 5 * kDegree);
  EXPECT_DOUBLE_EQ(d.belts[0].slack, 0.005);
  const Table1D& ax = d.pulse.acceleration.at("x");
  EXPECT_DOUBLE_EQ(ax(0.05), -14 * kStandardGravity);
  EXPECT_DOUBLE_EQ(ax(0.2), 0.0) << "a pulse is zero after its last point";
  EXPECT_DOUBLE_EQ(d.output.print_interval, 0.01);
  EXPECT_EQ(d.output.strip_times.size(), 6u);
  EXPECT_DOUBLE_EQ(d.output.animation_time_scale, 1.0);
  EXPECT_EQ(d.files.size(), 2u) << "the deck and the occupant file";
  EXPECT_EQ(d.hash.size(), 64u);
}

TEST(LoadDeck, AnimationTimeScaleIsReadAndMustBePositive) {
  const std::string deck = R"(
title: slow motion
pulse:
  acceleration: {x: [[0, 0], [0.1, -100], [0.2, 0]]}
solver: {t_end: 0.2}
output: {animation_time_scale: SCALE}
)";
  auto with = [&](const std::string& scale) { return write_with(deck, "SCALE", scale, "time_scale.yaml"); };
  EXPECT_DOUBLE_EQ(load_deck(with("10")).output.animation_time_scale, 10.0);
  EXPECT_THROW(load_deck(with("0")), InputError);
}

// output.film_interval: absent is 0 (the films use the print frames); else positive, at most
// t_end and a whole number of channel intervals, each failure naming the key.
TEST(LoadDeck, FilmIntervalIsReadAndChecked) {
  const std::string deck = R"(
title: film
pulse:
  acceleration: {x: [[0, 0], [0.1, -100], [0.2, 0]]}
solver: {t_end: 0.2}
output: {channel_interval: 0.0001FILM}
)";
  auto with = [&](const std::string& film) { return write_with(deck, "FILM", film, "film_interval.yaml"); };
  EXPECT_DOUBLE_EQ(load_deck(with("")).output.film_interval, 0.0);
  EXPECT_DOUBLE_EQ(load_deck(with(", film_interval: 0.001")).output.film_interval, 0.001);
  EXPECT_DOUBLE_EQ(load_deck(with(", film_interval: 1 ms")).output.film_interval, 0.001);
  for (const char* bad : {", film_interval: 0", ", film_interval: -0.001", ", film_interval: 0.3",
                          ", film_interval: 0.00015", ", film_interval: 0.00005"}) {
    try {
      load_deck(with(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("film_interval"), std::string::npos) << bad << ": " << e.what();
    }
  }
}

TEST(LoadDeck, EnglishUnitsConvertAtTheBoundary) {
  const auto deck = write_temp("english.yaml", R"(
title: english
units: english
pulse:
  initial_velocity: [588, 0, 0]
  acceleration: {x: [[0, 0], [0.1, -3474.81], [0.2, 0]]}
solver: {t_end: 0.2}
surfaces:
  - {name: floor, corners: [[0, 0, 0], [10, 0, 0], [0, 10, 0]], thickness: 2}
)");
  const DeckSpec d = load_deck(deck);
  EXPECT_DOUBLE_EQ(d.gravity, 386.09 * 0.0254);
  EXPECT_DOUBLE_EQ(d.pulse.v0_S.x(), 588 * 0.0254);
  EXPECT_DOUBLE_EQ(d.pulse.acceleration.at("x")(0.1), -3474.81 * 0.0254);
  EXPECT_DOUBLE_EQ(d.surfaces[0].thickness, 2 * 0.0254);
  EXPECT_DOUBLE_EQ(d.surfaces[0].corners[1].x(), 10 * 0.0254);
}

TEST(LoadDeck, IncludesAreFollowedAndHashed) {
  write_temp("solver_part.yaml", "t_end: 0.3\nintegrator: rk4\n");
  const auto deck = write_temp("with_include.yaml", R"(
title: include
pulse: {initial_velocity: [1, 0, 0]}
solver: !include solver_part.yaml
)");
  const DeckSpec a = load_deck(deck);
  EXPECT_DOUBLE_EQ(a.solver.t_end, 0.3);
  EXPECT_EQ(a.files.size(), 2u);
  write_temp("solver_part.yaml", "t_end: 0.25\nintegrator: rk4\n");
  const DeckSpec b = load_deck(deck);
  EXPECT_NE(a.hash, b.hash) << "changing an included file changes the deck hash";
}

TEST(LoadDeck, ErrorsInsideAnIncludedFileNameThatFile) {
  write_temp("bad_part.yaml", "t_end: 0.3\nintegrater: rk4\n");
  const auto deck = write_temp("with_bad_include.yaml", "title: x\npulse: {initial_velocity: [1, 0, 0]}\nsolver: !include bad_part.yaml\n");
  try {
    load_deck(deck);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (deck.parent_path() / "bad_part.yaml").string());
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.key_path(), "solver.integrater");
    EXPECT_NE(std::string(e.what()).find("did you mean 'integrator'?"), std::string::npos);
  }
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

// Every standard occupant in data/occupants loads through the deck loader (not only as YAML),
// with the totals its source states.
TEST(LoadDeck, StandardOccupantsLoad) {
  const std::map<std::string, double> stated_weight_lbf = {
      {"tti-95th-male", 213.181}, {"tti-5th-female", 103.403}, {"tti-6yr-child", 49.483}};
  const std::vector<std::string> names = standard_occupants(default_data_dir());
  ASSERT_GE(names.size(), 7u);
  for (const std::string& name : names) {
    const auto deck = write_temp("occ_" + name + ".yaml",
                                 "title: t\noccupants:\n  - {name: a, model: " + name +
                                     ", position: {pelvis: [0, 0, 0.4]}}\npulse: {initial_velocity: [1, 0, 0]}\n"
                                     "solver: {t_end: 0.1}\n");
    const DeckSpec d = load_deck(deck);
    const OccupantModelSpec& m = d.occupants.at(0).model;
    EXPECT_GE(m.segments.size(), 11u) << name;
    if (auto it = stated_weight_lbf.find(name); it != stated_weight_lbf.end())
      // Weights in english files are at g = 386.09 in/s^2; 1e-9 relative is round-off.
      EXPECT_NEAR(m.total_mass() * kEnglishGravity / kPoundForce, it->second, it->second * 1e-9) << name;
  }
}

TEST(LoadDeck, HybridThreeHasItsFifteenSegmentsAndTables) {
  const auto deck = write_temp("h3.yaml",
                               "title: t\noccupants:\n  - {name: a, model: hybrid3-50th, position: {pelvis: [0, 0, 0.4]}}\n"
                               "pulse: {initial_velocity: [1, 0, 0]}\nsolver: {t_end: 0.1}\n");
  const OccupantSpec o = load_deck(deck).occupants.at(0);
  EXPECT_EQ(o.model.segments.size(), 15u);
  EXPECT_NEAR(o.model.total_mass(), 75.254, 1e-9);
  EXPECT_EQ(o.posture, "initial");
  const int neck = o.model.find_segment("neck");
  ASSERT_GE(neck, 0);
  const JointSpec& j = *o.model.segments[neck].joint;
  EXPECT_EQ(j.type, "flexion_torsion");
  ASSERT_TRUE(j.resistance.flexion.has_value());
  EXPECT_DOUBLE_EQ((*j.resistance.flexion)(0.39), 30.0);  // madymo-hybrid3.md §4.3 neck flexion point
  EXPECT_DOUBLE_EQ(j.resistance.damping, 2.30);
}

}  // namespace
}  // namespace sim
