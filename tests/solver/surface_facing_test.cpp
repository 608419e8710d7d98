// A floor given with its corners in the order that turns its normal down, away from the block
// resting above it, is reported (run: summary warnings; check: printed); the same floor the right
// way round is not.
#include <gtest/gtest.h>

#include "sim/solver/dynamics.h"
#include "sim/solver/surface_facing.h"
#include "solver_test_util.h"

namespace {

using namespace solver_test;

constexpr const char* kUp = "[[-1, -1, 0], [1, -1, 0], [1, 1, 0]]";    // (P2 − P1) × (P3 − P2) = +z
constexpr const char* kDown = "[[1, -1, 0], [-1, -1, 0], [-1, 1, 0]]";  // −z

std::string block_over_floor(const std::string& corners) {
  return R"(title: block over a floor
units: SI
occupants:
  - name: occ
    model:
      name: block
      units: SI
      segments:
        - {name: block, parent: ~, mass: 10, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1],
           ellipsoids: [{name: block, semi_axes: [0.1, 0.1, 0.1]}]}
    position: {pelvis: [0, 0, 0.3]}
    seating: {method: none}
surfaces:
  - {name: floor, kind: floor, corners: )" + corners + R"(}
contacts:
  - {name: floor, bodies: [occ.block], surface: floor, law: {type: linear, stiffness: 100000}}
pulse: {}
solver: {t_end: 0.01, integrator: rk4, dt: 1e-4}
output: {channel_interval: 0.001, print_interval: 0.005, frames: false, animation: false, report: false}
criteria: {regulation: none}
)";
}

std::vector<sim::ModelWarning> warnings_of(const std::string& name, const std::string& corners) {
  const fs::path deck = write_text(fresh_dir(name) / "deck.yaml", block_over_floor(corners));
  const sim::solver::Model m = sim::solver::build_model(sim::load_deck(deck));
  return sim::solver::surfaces_facing_away(m, sim::solver::initial_state(m));
}

TEST(SurfaceFacing, AFloorFacingDownIsReportedAndOneFacingUpIsNot) {
  EXPECT_TRUE(warnings_of("facing_up", kUp).empty());
  const std::vector<sim::ModelWarning> w = warnings_of("facing_down", kDown);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].id, "surface.faces_away");
  EXPECT_EQ(w[0].where, "surface floor");
  EXPECT_NE(w[0].message.find("the nearest 0.3 m"), std::string::npos) << w[0].message;
}

TEST(SurfaceFacing, RunAndCheckSayIt) {
  const fs::path dir = fresh_dir("facing_cli");
  const fs::path deck = write_text(dir / "deck.yaml", block_over_floor(kDown));
  const sim::Recording r = run_deck(deck);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.front().id, "surface.faces_away");
  const ExeResult check = run_seatsim("check \"" + deck.string() + "\"", dir / "check.log");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("warning: surface 'floor' faces away from all 1 bodies over it"), std::string::npos) << check.output;
}

}  // namespace
