// Tests sim/deck/overrides.cpp and their use in load_deck: a --set replaces exactly the value it
// names (in the deck's units, below !include too), is validated as the deck is, and enters the
// deck hash independently of the order it was given in.
#include "sim/deck/overrides.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/core/error.h"
#include "sim/core/units.h"
#include "sim/deck/load_deck.h"

namespace sim {
namespace {

const std::filesystem::path kBase = std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "deck" / "base.yaml";

DeckSpec load_with(const std::vector<std::string>& overrides, const std::filesystem::path& deck = kBase) {
  LoadOptions o;
  o.overrides = overrides;
  return load_deck(deck, o);
}

// The InputError a load with these overrides throws.
InputError refusal(const std::vector<std::string>& overrides) {
  try {
    load_with(overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the overrides were accepted";
  return InputError({}, "", "");
}

TEST(DeckOverrides, NumericSegmentsAreElementIndices) {
  EXPECT_EQ(deck::key_path_of("occupants.0.position.pelvis"), "occupants[0].position.pelvis");
  EXPECT_EQ(deck::key_path_of("occupants[0].mass"), "occupants[0].mass");
  EXPECT_EQ(deck::key_path_of("seat.places.1.pan_angle"), "seat.places[1].pan_angle");
  EXPECT_THROW(deck::key_path_of("solver..t_end"), InputError);
}

TEST(DeckOverrides, ReplaceOnlyTheValueNamedInTheDecksUnits) {
  const DeckSpec base = load_with({});
  const DeckSpec d = load_with({"seat.places.0.pan_angle=7.5 deg", "solver.t_end=150 ms",
                                "occupants.0.position.pelvis=[0.12, 0, 0.36]", "belts.0.webbing.slack=0.002"});
  EXPECT_DOUBLE_EQ(d.seat.places[0].pan_angle, 7.5 * kDegree);
  EXPECT_DOUBLE_EQ(d.solver.t_end, 0.15);
  EXPECT_DOUBLE_EQ(d.occupants[0].p_SP.x(), 0.12);
  EXPECT_DOUBLE_EQ(d.belts[0].slack, 0.002);
  EXPECT_DOUBLE_EQ(d.seat.places[0].back_angle, base.seat.places[0].back_angle);
  EXPECT_DOUBLE_EQ(d.solver.dt, base.solver.dt);
}

TEST(DeckOverrides, ReachIntoAnIncludedFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seatsim_overrides_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(kBase);
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string inline_solver = "solver:\n  t_end: 0.2\n  integrator: rk4\n  dt: 1e-4\n";
  text.replace(text.find(inline_solver), inline_solver.size(), "solver: !include solver.yaml\n");
  std::ofstream(dir / "deck.yaml") << text;
  std::ofstream(dir / "solver.yaml") << "t_end: 0.2\nintegrator: rk4\ndt: 1e-4\n";
  std::filesystem::copy_file(kBase.parent_path() / "two_link.yaml", dir / "two_link.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_DOUBLE_EQ(load_with({"solver.t_end=0.1"}, dir / "deck.yaml").solver.t_end, 0.1);
  std::filesystem::remove_all(dir);
}

TEST(DeckOverrides, AreValidatedAsTheDeckIs) {
  const InputError range = refusal({"solver.t_end=-1"});
  EXPECT_EQ(range.key_path(), "solver.t_end");
  EXPECT_EQ(range.where().file, "--set");
  EXPECT_NE(range.message().find("expected a time > 0 s, found '-1'"), std::string::npos) << range.what();
  const InputError unit = refusal({"belts.0.webbing.slack=3 kg"});
  EXPECT_NE(unit.message().find("expected a length"), std::string::npos) << unit.what();
  const InputError typo = refusal({"solver.t_ned=0.1"});
  EXPECT_EQ(typo.key_path(), "solver.t_ned");
  EXPECT_NE(typo.message().find("did you mean 't_end'"), std::string::npos) << typo.what();
  const InputError index = refusal({"occupants.3.place=1"});
  EXPECT_NE(index.message().find("no element 3: 'occupants' has 1"), std::string::npos) << index.what();
  const InputError absent = refusal({"airbags.0.name=x"});
  EXPECT_NE(absent.message().find("'airbags' is not written in the deck"), std::string::npos) << absent.what();
  const InputError malformed = refusal({"solver.t_end"});
  EXPECT_NE(malformed.message().find("expected key.path=value"), std::string::npos) << malformed.what();
}

TEST(DeckOverrides, EnterTheHashWhateverTheirOrder) {
  const std::string plain = load_with({}).hash;
  const std::string ab = load_with({"solver.t_end=0.15", "seat.places.0.pan_angle=6 deg"}).hash;
  const std::string ba = load_with({"seat.places.0.pan_angle=6 deg", "solver.t_end=0.15"}).hash;
  EXPECT_EQ(ab, ba);
  EXPECT_NE(ab, plain);
  EXPECT_NE(load_with({"solver.t_end=0.16", "seat.places.0.pan_angle=6 deg"}).hash, ab);
  EXPECT_EQ(load_with({"solver.t_end=0.1", "solver.t_end=0.15", "seat.places.0.pan_angle=6 deg"}).hash, ab)
      << "a later --set of the same key replaces the earlier";
}

}  // namespace
}  // namespace sim
