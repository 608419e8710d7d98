// An adaptive pair whose dt_max is within the channel interval steps onto every sample
// (sim/solver/simulate.cpp, lands_on_samples); with a larger dt_max it samples its continuous
// extension. Both must give the same motion to the integrator's accuracy, the landing run its
// samples exactly on the grid, and the manifest must say which one ran.
#include <gtest/gtest.h>

#include <cmath>

#include "solver_test_util.h"

namespace {

using namespace solver_test;

// The belted seated 50th of the solver benchmark (16 g, lap and shoulder belt, 1 ms channels),
// integrated by bs3 at tight tolerances with the given step bound.
sim::Recording run_belted(const std::string& name, const std::string& dt_max) {
  std::string text = read_text(fs::path(SEATSIM_TEST_DATA_DIR) / "solver" / "somta50_sled_belted.yaml");
  const std::string rk4 = "solver: {t_end: 0.2, integrator: rk4, dt: 1e-4}";
  text.replace(text.find(rk4), rk4.size(),
               "solver: {t_end: 0.2, integrator: bs3, rtol: 1e-7, atol: 1e-9, dt: 1e-4, dt_max: " + dt_max + "}");
  return run_deck_text(name, text);
}

TEST(SampleLanding, LandsOnTheGridAndAgreesWithTheContinuousExtension) {
  const sim::Recording landing = run_belted("landing", "1e-3");
  const sim::Recording free = run_belted("free", "2e-3");
  EXPECT_NE(landing.facts.integrator.find("bs3 (Bogacki–Shampine 3(2)), rtol 1e-07, atol 1e-09, steps ≤ 1000 µs, "
                                          "landing on every 1000 µs channel sample"),
            std::string::npos)
      << landing.facts.integrator;
  EXPECT_NE(free.facts.integrator.find("channels from its continuous extension"), std::string::npos)
      << free.facts.integrator;

  ASSERT_EQ(landing.time.size(), 201u);
  for (size_t k = 0; k < landing.time.size(); ++k) ASSERT_EQ(landing.time[k], static_cast<double>(k) * 1e-3) << k;
  EXPECT_GE(landing.facts.steps, 200);

  // Both integrate to rtol 1e-7: the pelvis path agrees to under a micrometre (measured 0.17 µm),
  // and the belt force (a stiff, history-dependent channel) to 1e-5 of its peak (measured 3e-6).
  ASSERT_EQ(free.time.size(), landing.time.size());
  const sim::Channel& x_landing = channel(landing, "occ.pelvis.position.x");
  const sim::Channel& x_free = channel(free, "occ.pelvis.position.x");
  const sim::Channel& f_landing = channel(landing, "belt.shoulder.lap.force");
  const sim::Channel& f_free = channel(free, "belt.shoulder.lap.force");
  double dx = 0.0, df = 0.0;
  for (size_t k = 0; k < landing.time.size(); ++k) {
    dx = std::max(dx, std::abs(x_landing.values[k] - x_free.values[k]));
    df = std::max(df, std::abs(f_landing.values[k] - f_free.values[k]));
  }
  EXPECT_GT(max_abs(f_landing), 1000.0);  // the belt is loaded: the comparison means something
  EXPECT_LT(dx, 1e-6);
  EXPECT_LT(df, 1e-5 * max_abs(f_landing));
}

}  // namespace
