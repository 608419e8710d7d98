// The solver loop evaluates the dynamics (one ABA each) 4 times per RK4 step (issue 23): the
// stages k2, k3, k4 and the evaluation after the step's commit, which is both the sample's and
// the next step's k1. Counted, not timed.
#include <gtest/gtest.h>

#include "solver_test_util.h"

namespace {

using namespace solver_test;

// The stepping's evaluations and steps of a test deck (tests/data/solver) run to t_end.
sim::solver::RunDiagnostics run_to(const std::string& deck, double t_end) {
  sim::LoadOptions options;
  options.overrides = {"solver.t_end=" + num(t_end)};
  const sim::solver::Model m =
      sim::solver::build_model(sim::load_deck(std::string(SEATSIM_TEST_DATA_DIR) + "/solver/" + deck, options));
  sim::solver::RunDiagnostics d;
  (void)sim::solver::simulate(m, {}, &d);
  return d;
}

// 100 more steps cost 400 more evaluations; the first step's k1 is the only one not left by the
// step before it.
void expect_four_per_step(const std::string& deck) {
  const sim::solver::RunDiagnostics a = run_to(deck, 0.01), b = run_to(deck, 0.02);
  ASSERT_EQ(a.steps, 100);
  ASSERT_EQ(b.steps, 200);
  EXPECT_EQ(b.evaluations - a.evaluations, 4 * (b.steps - a.steps));
  EXPECT_EQ(a.evaluations, 4 * a.steps + 1);
}

TEST(EvaluationCount, FourPerRk4StepInFreeFlight) { expect_four_per_step("somta50_free.yaml"); }
TEST(EvaluationCount, FourPerRk4StepSeatedWithContacts) { expect_four_per_step("somta50_sled.yaml"); }
TEST(EvaluationCount, FourPerRk4StepOnACoupledFeSeat) { expect_four_per_step("fe_stool.yaml"); }

}  // namespace
