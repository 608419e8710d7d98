// Every FE-seat sample deck passes `seatsim check` and its summary describes the model the deck
// means: the CAMI A83-085 seat of SOM-TA Figure 43 (26 nodes, 33 elements, 8 sections, 4 support
// nodes, EAs 21 and 24), three occupants, the pulse.
#include <gtest/gtest.h>

#include "fe_run_util.h"

namespace fe_samples {
namespace {

CommandResult check(const std::string& folder) { return run_seatsim("check " + quoted(sample_deck(folder))); }

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "missing '" << part << "' in:\n" << text;
}

// SOM-TA Figure 43 header ":6 3 3 4 6 0 8 0,5": 26 nodes, 33 elements, 3 materials, 4 supports,
// 8 sections; SOM-TA 5.3: the EAs are beams 21 and 24.
void expect_cami_seat(const std::string& summary) {
  expect_contains(summary, "seat:    finite elements, 26 nodes, 33 elements, 8 sections, 3 materials, 4 supports, "
                           "2 absorbers (quasi_static)");
}

void expect_three_part572_occupants(const std::string& summary) {
  expect_contains(summary, "occupants: 3");
  for (const char* name : {"aisle (place 1)", "center (place 2)", "window (place 3)"})
    expect_contains(summary, std::string(name) + ": somta-part572-50th-3d, 12 segments");
  expect_contains(summary, "belts: 3");
}

TEST(FeSampleDecks, CamiA83085Checks) {
  const CommandResult r = check("cami-a83-085");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_cami_seat(r.output);
  expect_three_part572_occupants(r.output);
  expect_contains(r.output, "units:   english");
  // Six cushions on the seat nodes and the floor (no footrest: samples/cami-a83-085/deck.yaml).
  expect_contains(r.output, "surfaces: 7");
  // The 16-point table as decoded: 15 legible points, peak 9.9 g at 0.0667 s.
  expect_contains(r.output, "x: 15 points over 0.264 s, peak -9.9 g at 0.0667 s");
  expect_contains(r.output, "solver:  bs3, t_end 0.3 s");
  expect_contains(r.output, "views: left right front oblique");
  expect_contains(r.output, "criteria: far25.562");
}

TEST(FeSampleDecks, Far25Test1Checks) {
  const CommandResult r = check("far25-562-test1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_cami_seat(r.output);
  expect_three_part572_occupants(r.output);
  expect_contains(r.output, "standard      far25.562-test1");
}

TEST(FeSampleDecks, Far25Test2Checks) {
  const CommandResult r = check("far25-562-test2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_cami_seat(r.output);
  expect_three_part572_occupants(r.output);
  expect_contains(r.output, "standard      far25.562-test2");
}

TEST(FeSampleDecks, HelicopterTroopSeatChecks) {
  const CommandResult r = check("helicopter-troop-seat");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r.output, "seat:    finite elements, 10 nodes, 11 elements, 4 sections, 3 materials, 5 supports, "
                            "1 absorbers (dynamic)");
  expect_contains(r.output, "occupants: 1");
  expect_contains(r.output, "standard      far27.562-test1");
  expect_contains(r.output, "criteria: far27.562 and 3 requirement(s) of the deck");
}

}  // namespace
}  // namespace fe_samples
