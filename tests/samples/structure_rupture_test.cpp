// A seat that breaks, through `seatsim run` (tests/data/samples/seat_only_rupture.yaml: two
// collinear bars sharing a load until the fitting of one breaks): the rupture as an event in
// summary.json and recording.json, the reactions redistributing in the channels, the broken beam in
// the snapshots, and the verdicts it fails; and the deck errors of a rupture law.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "fe_run_util.h"

namespace {

using namespace fe_samples;
namespace fs = std::filesystem;

constexpr double kRate = 40e3 / 0.01;  // N/s, the load on node 2
constexpr double kFitting = 9.1e3;     // N, reached at F/2 = 9.1 kN: t = 4.55 ms

const nlohmann::json* verdict(const nlohmann::json& summary, const std::string& id) {
  for (const nlohmann::json& v : summary["verdicts"])
    if (v["id"] == id) return &v;
  return nullptr;
}

// The sample of a channel at time t (the channel interval is 0.1 ms).
double sample(const sim::Recording& rec, const std::string& channel, double t) {
  const sim::Channel* c = rec.find(channel);
  EXPECT_NE(c, nullptr) << channel;
  if (c == nullptr) return NAN;
  for (size_t k = 0; k < rec.time.size(); ++k)
    if (std::abs(rec.time[k] - t) < 1e-9) return c->values[k];
  ADD_FAILURE() << "no sample at " << t;
  return NAN;
}

TEST(StructureRupture, TheFittingBreaksAtItsAllowableAndTheLoadRedistributes) {
  const DeckRun run = run_test_deck("seat_only_rupture.yaml", "--no-frames");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const nlohmann::json s = nlohmann::json::parse(run.summary);
  const nlohmann::json& ruptures = s["structure"]["ruptures"];
  ASSERT_EQ(ruptures.size(), 1u) << s["structure"].dump(1);
  const nlohmann::json& r = ruptures[0];
  EXPECT_EQ(r["element"], 1);
  EXPECT_EQ(r["end"], "j");
  EXPECT_EQ(r["cause"], "fitting");
  EXPECT_EQ(r["unit"], "N");
  // Broken at the first solve whose load reaches the allowable: within one 0.1 ms step of 4.55 ms.
  const double t = r["time_s"];
  EXPECT_GE(t, kFitting * 2 / kRate - 1e-9);
  EXPECT_LE(t, kFitting * 2 / kRate + 1e-4 + 1e-9);
  EXPECT_NEAR(r["value"].get<double>(), kRate * t / 2, 1e-6 * kFitting);
  EXPECT_GE(r["value"].get<double>(), kFitting);

  const nlohmann::json* broke = verdict(s, "seat.rupture");
  ASSERT_NE(broke, nullptr);
  EXPECT_EQ((*broke)["pass"], false);
  EXPECT_NEAR((*broke)["time_s"].get<double>(), t, 1e-12);
  const nlohmann::json* fittings = verdict(s, "seat.fittings");
  ASSERT_NE(fittings, nullptr);
  EXPECT_EQ((*fittings)["pass"], false);
  EXPECT_NEAR((*fittings)["value"].get<double>(), r["value"].get<double>(), 1e-9 * kFitting);  // the load it broke at
  EXPECT_EQ(s["verdict"], "fail");

  // The channels: both supports carry F/2 before, node 3 all of F after; the count steps to 1.
  ASSERT_TRUE(run.recording);
  const sim::Recording& rec = *run.recording;
  for (double at : {0.002, 0.004}) {
    EXPECT_NEAR(std::abs(sample(rec, "seat.reaction.n1.force.z", at)), kRate * at / 2, 1e-6 * kRate * at) << at;
    EXPECT_NEAR(std::abs(sample(rec, "seat.reaction.n3.force.z", at)), kRate * at / 2, 1e-6 * kRate * at) << at;
    EXPECT_EQ(sample(rec, "seat.ruptures", at), 0.0);
  }
  for (double at : {0.006, 0.01}) {
    EXPECT_NEAR(sample(rec, "seat.reaction.n1.force.z", at), 0.0, 1e-6 * kRate * at) << at;
    EXPECT_NEAR(std::abs(sample(rec, "seat.reaction.n3.force.z", at)), kRate * at, 1e-6 * kRate * at) << at;
    EXPECT_EQ(sample(rec, "seat.ruptures", at), 1.0);
    EXPECT_NEAR(sample(rec, "seat.fitting.e1.j.force", at), 0.0, 1e-6);
  }
  EXPECT_NEAR(sample(rec, "seat.fitting.e1.j.force", 0.004), kRate * 0.004 / 2, 1e-6 * kRate * 0.004);

  // The snapshots draw element 1 broken at its end j from the rupture on, intact before.
  ASSERT_FALSE(rec.snapshots.empty());
  for (const sim::Snapshot& snap : rec.snapshots)
    for (const sim::SnapBeam& b : snap.beams)
      if (b.element == 1) EXPECT_EQ(b.broken_end, snap.time >= t - 1e-12 ? 1 : -1) << snap.time;
  ASSERT_EQ(rec.structure.ruptures.size(), 1u);  // and recording.json keeps the event
  EXPECT_EQ(rec.structure.ruptures[0].element, 1);
}

// The deck with each (regex, replacement) applied, in a temporary file.
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / "seat_only_rupture.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string changed = std::regex_replace(text, std::regex(from), to);
  EXPECT_NE(changed, text) << from;
  const fs::path path = fs::temp_directory_path() / ("seatsim_rupture_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << changed;
  return path.string();
}

void expect_deck_error(const std::string& deck, const std::string& key, const std::string& message) {
  const CommandResult r = run_seatsim("check " + quoted(deck));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seatsim_rupture_"), std::string::npos) << "names the file: " << r.output;
  fs::remove(deck);
}

TEST(StructureRupture, BadRuptureLawsAreDeckErrors) {
  expect_deck_error(variant("allowable_load: 9.1 kN", "allowable_load: -9.1 kN"), "allowable_load", "");
  expect_deck_error(variant("allowable_load: 9.1 kN", "allowable_load: 9.1 MPa"), "allowable_load", "");
  expect_deck_error(variant("density: 7850\n", "density: 7850\n      rupture: always\n"), "rupture", "elongation");
  // A rupture at the elongation needs the allowable it breaks at.
  expect_deck_error(variant("allowables: \\{yield: 1000 MPa, ultimate: 1200 MPa, elongation: 0.1, basis: test values\\}\n",
                            "allowables: {yield: 1000 MPa}\n      rupture: elongation\n"),
                    "rupture", "needs allowables.elongation");
  // An energy absorber replaces its element's beam: a fitting on it is refused.
  expect_deck_error(variant("  loads:\n", "  absorbers:\n    - {element: 1, type: constant, load: 5 kN}\n  loads:\n"),
                    "fitting_j", "energy absorber");
}

}  // namespace
