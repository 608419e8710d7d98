// Tests output.film_interval in sim/solver/simulate.cpp: film snapshots come at every film time,
// the channels, print snapshots and steps do not change with them, and a film snapshot is the
// very pose a run printing at the film interval draws (exactly: both are taken at channel
// samples, which the fixed-step integrators land on and the adaptive ones reach by their
// continuous extension, never by interpolating snapshots).
#include <gtest/gtest.h>

#include <string>

#include "cushion_case.h"

namespace {

using namespace solver_test;

constexpr double kFilm = 0.002;  // s: two channel samples of the cushion deck (1 ms)

// The cushion case over 20 ms with `integrator`, its output line given `output_keys`.
std::string deck(const std::string& integrator, const std::string& output_keys) {
  CushionCase c;
  c.t_end = 0.02;
  std::string d = cushion_deck(c);
  const std::string rk4 = "integrator: rk4, dt: 1e-4";
  d.replace(d.find(rk4), rk4.size(), integrator);
  const std::string print = "print_interval: 0.01";
  d.replace(d.find(print), print.size(), output_keys);
  return d;
}

void expect_same_pose(const sim::Snapshot& a, const sim::Snapshot& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_TRUE(a.R_WS == b.R_WS && a.p_WS == b.p_WS) << "sled at t = " << a.time;
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size(); ++i)
    EXPECT_TRUE(a.bodies[i].p_WBcm == b.bodies[i].p_WBcm && a.bodies[i].R_WB == b.bodies[i].R_WB)
        << a.bodies[i].name << " at t = " << a.time;
  ASSERT_EQ(a.ellipsoids.size(), b.ellipsoids.size());
  for (size_t i = 0; i < a.ellipsoids.size(); ++i)
    EXPECT_TRUE(a.ellipsoids[i].p_WE == b.ellipsoids[i].p_WE && a.ellipsoids[i].R_WE == b.ellipsoids[i].R_WE)
        << a.ellipsoids[i].name << " at t = " << a.time;
  ASSERT_EQ(a.belts.size(), b.belts.size());
  for (size_t i = 0; i < a.belts.size(); ++i) EXPECT_TRUE(a.belts[i].path_W == b.belts[i].path_W) << a.belts[i].name;
}

class FilmInterval : public testing::TestWithParam<std::string> {};

TEST_P(FilmInterval, FilmSnapshotsComeAtEveryFilmTime) {
  const sim::Recording r =
      run_deck_text("film_times", deck(GetParam(), "print_interval: 0.01, film_interval: " + num(kFilm)));
  ASSERT_EQ(r.film_snapshots.size(), 11u) << "0 to 20 ms every 2 ms";
  for (size_t k = 0; k < r.film_snapshots.size(); ++k) EXPECT_NEAR(r.film_snapshots[k].time, k * kFilm, 1e-12);
  EXPECT_EQ(r.scene.film_interval, kFilm);
  EXPECT_EQ(r.snapshots.size(), 3u) << "the print snapshots stay every 10 ms";
}

TEST_P(FilmInterval, ChannelsPrintSnapshotsAndStepsDoNotChange) {
  const sim::Recording without = run_deck_text("film_without", deck(GetParam(), "print_interval: 0.01"));
  const sim::Recording with =
      run_deck_text("film_with", deck(GetParam(), "print_interval: 0.01, film_interval: " + num(kFilm)));
  EXPECT_TRUE(without.film_snapshots.empty());
  EXPECT_EQ(without.facts.steps, with.facts.steps);
  EXPECT_EQ(without.facts.rejected_steps, with.facts.rejected_steps);
  ASSERT_TRUE(without.time == with.time);
  ASSERT_EQ(without.channels.size(), with.channels.size());
  for (size_t i = 0; i < with.channels.size(); ++i)
    EXPECT_TRUE(without.channels[i].values == with.channels[i].values) << with.channels[i].name;
  ASSERT_EQ(without.snapshots.size(), with.snapshots.size());
  for (size_t k = 0; k < with.snapshots.size(); ++k) expect_same_pose(without.snapshots[k], with.snapshots[k]);
}

TEST_P(FilmInterval, AFilmSnapshotIsThePrintSnapshotOfARunPrintingAtThatInterval) {
  const sim::Recording film =
      run_deck_text("film_fine", deck(GetParam(), "print_interval: 0.01, film_interval: " + num(kFilm)));
  const sim::Recording print = run_deck_text("film_print", deck(GetParam(), "print_interval: " + num(kFilm)));
  ASSERT_EQ(film.film_snapshots.size(), print.snapshots.size());
  for (size_t k = 0; k < print.snapshots.size(); ++k) expect_same_pose(film.film_snapshots[k], print.snapshots[k]);
}

// rk4 lands on every channel sample; dopri5 at its default dt_max (0.5 ms < 1 ms) does too; bs3
// with dt_max above the channel interval samples its continuous extension.
INSTANTIATE_TEST_SUITE_P(Integrators, FilmInterval,
                         testing::Values("integrator: rk4, dt: 1e-4", "integrator: dopri5",
                                         "integrator: bs3, rtol: 1e-4, atol: 1e-6, dt_max: 0.002"),
                         [](const testing::TestParamInfo<std::string>& p) {
                           return std::string(p.param.substr(12, p.param.find(',') == std::string::npos
                                                                        ? std::string::npos
                                                                        : p.param.find(',') - 12));
                         });

}  // namespace
