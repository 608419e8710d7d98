// The SOM-TA validation case CAMI A83-085 run as SOM-TA ran it, with its 2-D standard occupants
// (samples/cami-a83-085/deck-2d.yaml; docs/validation-cami-2d.md), compared with what SOM-TA
// section 5.3 reports (digest /work/shared/digest/somta.md §7.5): the seat does not fail, the EAs
// start stroking at their set loads (1,400 lb aisle, 2,800 lb window) and the seat translates.
// Also the planar constraint under the floor warp: the seat warps, the occupants stay in their
// planes. SOM-TA's "the chest contacts the knees at about 200 msec" is NOT asserted: with the
// 2-D file's assumed lumbar bending law no occupant reaches its knees (the write-up gives the
// closest approach and the sensitivity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <unistd.h>

#include "fe_run_util.h"
#include "sim/core/recording.h"
#include "sim/core/units.h"
#include "sim/io/recording_io.h"

namespace fe_samples {
namespace {

class CamiA83085TwoDRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new DeckRun(run_deck((std::filesystem::path(SEATSIM_SOURCE_DIR) / "samples" / "cami-a83-085" / "deck-2d.yaml").string()));
    if (run_->recording) recording_ = &*run_->recording;
  }
  static void TearDownTestSuite() {
    delete run_;
    recording_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(run_->result.exit_code, 0) << run_->result.output;
    ASSERT_NE(recording_, nullptr);
  }

  static const sim::Channel& channel(const std::string& name) {
    const sim::Channel* c = recording_->find(name);
    if (!c) throw std::runtime_error("no channel " + name);
    return *c;
  }

  static DeckRun* run_;
  static const sim::Recording* recording_;
};

DeckRun* CamiA83085TwoDRun::run_ = nullptr;
const sim::Recording* CamiA83085TwoDRun::recording_ = nullptr;

TEST_F(CamiA83085TwoDRun, SeatDoesNotFail) {
  // SOM-TA 5.3: "the seat did not fail". A collapsing seat has no quasi-static equilibrium, so
  // the seat solve diverges and the run ends early; every seat step must also solve coupled.
  EXPECT_FALSE(recording_->facts.diverged) << recording_->facts.divergence_message;
  EXPECT_NEAR(recording_->facts.t_end, 0.3, 1e-9);
  EXPECT_EQ(recording_->facts.seat_lagged_solves, 0);
}

TEST_F(CamiA83085TwoDRun, AbsorbersStrokeFromTheirSetLoads) {
  // SOM-TA 5.1/5.3: aisle EA (element 21) 1,400 lb, window EA (element 24) 2,800 lb. The force at
  // the first sample of stroke (> 0.01 mm, far above round-off, while the 1 % stroke hardening
  // adds only 0.3 N there) is the set load plus at most one 0.1 ms sample's change of the elastic
  // load: 2 %, as tests/samples/fe_cami_run_test.cpp (28 lb a sample, several times the 9 g
  // pulse's load rate). Both must stroke more than 1 mm (a margin above solver noise).
  const struct {
    const char* element;
    double set_load;
  } eas[] = {{"e21", 1400 * sim::kPoundForce}, {"e24", 2800 * sim::kPoundForce}};
  for (const auto& ea : eas) {
    const sim::Channel& stroke = channel(std::string("seat.absorber.") + ea.element + ".stroke");
    const sim::Channel& force = channel(std::string("seat.absorber.") + ea.element + ".force");
    const AbsorberOnset o = absorber_onset(stroke, force, 1e-5);
    ASSERT_TRUE(o.force_at_onset.has_value()) << ea.element << " never strokes";
    EXPECT_NEAR(*o.force_at_onset, ea.set_load, 0.02 * ea.set_load) << ea.element;
    EXPECT_GT(o.max_stroke, 1e-3) << ea.element;
  }
}

TEST_F(CamiA83085TwoDRun, SeatTranslatesRatherThanYaws) {
  // SOM-TA 5.1, figure 35: near-curvilinear translation (the 2:1 set loads match the 2:1 split of
  // a centred load between the leg planes). As fe_cami_run_test.cpp: the mean of the two strokes
  // at least three times half their difference; a seat yawing on one EA gives 1:1.
  auto largest = [](const sim::Channel& c) {
    double m = 0.0;
    for (double v : c.values) m = std::max(m, std::abs(v));
    return m;
  };
  const double aisle = largest(channel("seat.absorber.e21.stroke")), window = largest(channel("seat.absorber.e24.stroke"));
  EXPECT_GT(0.5 * (aisle + window), 3.0 * 0.5 * std::abs(aisle - window)) << aisle << " m, " << window << " m";
}

TEST_F(CamiA83085TwoDRun, OccupantsStayInTheirPlanesWhileTheSeatWarps) {
  // docs/solver.md: a planar occupant moves in the sled's x-z plane through its position's y. The
  // pulse is pure x, so that plane is fixed in W; the floor warp (node 9 down 2.68 in, 10 deg of
  // aisle-rail pitch) tilts the cushions and anchors under the occupants but cannot move them out
  // of it. Reduced coordinates hold the plane exactly: 1e-9 m is round-off on metres.
  const struct {
    const char* name;
    double y_in;
  } places[] = {{"aisle", -19.3}, {"center", 0.0}, {"window", 19.3}};
  for (const auto& p : places)
    for (const char* point : {"head", "chest", "pelvis"}) {
      const sim::Channel& y = channel(std::string(p.name) + "." + point + ".position.y");
      for (double v : y.values) ASSERT_NEAR(v, p.y_in * sim::kInch, 1e-9) << p.name << "." << point;
    }
}

}  // namespace
}  // namespace fe_samples
