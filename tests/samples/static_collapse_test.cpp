// A seat-only static analysis to collapse from a deck (seat.static_collapse, issue 7 item 10):
// tests/data/samples/static_portal_collapse.yaml, a fixed-base steel portal pushed sideways by
// displacement control, through `seatsim run` to summary.json and the recording.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fe_run_util.h"
#include "oracles/bent_cantilever.h"
#include "sim/core/units.h"
#include "sim/io/recording_io.h"

namespace {

using namespace fe_samples;
namespace fs = std::filesystem;

struct PortalRun {
  CommandResult result;
  nlohmann::json summary;
  sim::Recording recording;
};

PortalRun run_portal(const std::string& extra = "") {
  DeckRun run = run_deck((fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / "static_portal_collapse.yaml").string(),
                         "--no-frames " + extra);
  PortalRun r{run.result, {}, {}};
  if (!run.summary.empty()) r.summary = nlohmann::json::parse(run.summary);
  if (run.recording) r.recording = std::move(*run.recording);
  return r;
}

// The sway mechanism of hand calculation: four plastic hinges, H_c = 4·M_p/h with
// M_p = σ_y·b·d²/4 = 250 MPa · 0.04 m · (0.08 m)² / 4 = 16 kN·m and h = 2 m: 32 kN. A rectangular
// section reaches M_p only asymptotically and each Hermite hinge spreads over an element: at 25×
// the first-yield sway the load is within ~1 % of H_c (tests/fe PortalFrame: 0.7 %); 2 % is the
// brief's hand-calculation tolerance and still rejects the weak-axis answer (H = 16 kN).
TEST(StaticCollapseRun, PortalFrameCollapsesAtTheHandCalculatedLoad) {
  const PortalRun r = run_portal();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  ASSERT_TRUE(r.summary.contains("static_collapse")) << r.summary.dump(2);
  const nlohmann::json& c = r.summary["static_collapse"];
  const double Hc = 4 * 250e6 * 0.04 * 0.08 * 0.08 / 4 / 2.0;
  EXPECT_NEAR(c["limit_load_N"].get<double>(), Hc, 0.02 * Hc);
  EXPECT_NEAR(c["limit_load_factor"].get<double>(), Hc / 1000.0, 0.02 * Hc / 1000.0);  // reference load 1 kN
  EXPECT_EQ(c["control"], "node 9 x");
  EXPECT_FALSE(r.recording.facts.diverged) << r.recording.facts.divergence_message;
  ASSERT_TRUE(r.recording.facts.static_collapse.has_value());  // and it survives the recording's round trip
  EXPECT_DOUBLE_EQ(r.recording.facts.static_collapse->limit_load, c["limit_load_N"].get<double>());
}

// Statics along the whole path: the two feet's horizontal reactions carry the applied load λ·1 kN
// at every point (to the solver's residual, 1e-8 of the forces), and the driven node's channel
// follows the increments 0.15 m / 60.
TEST(StaticCollapseRun, ReactionsBalanceTheLoadAlongThePath) {
  const PortalRun r = run_portal("--no-report");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const sim::Recording& rec = r.recording;
  const sim::Channel* load = rec.find("seat.static.load");
  const sim::Channel* u = rec.find("seat.static.displacement");
  const sim::Channel* left = rec.find("seat.reaction.n1.force.x");
  const sim::Channel* right = rec.find("seat.reaction.n25.force.x");
  ASSERT_TRUE(load && u && left && right);
  ASSERT_EQ(load->values.size(), 61u);  // the start and 60 increments
  for (size_t k = 0; k < load->values.size(); ++k) {
    EXPECT_NEAR(left->values[k] + right->values[k], -load->values[k], 1e-6 * 32e3 + 1e-3) << "point " << k;
    EXPECT_NEAR(u->values[k], 0.15 * static_cast<double>(k) / 60.0, 1e-9) << "point " << k;
  }
  EXPECT_GT(load->values.back(), 0.9 * 32e3);  // it did load the frame to near collapse
}

// `seatsim run` on a tests/data/samples deck with one piece of its text replaced: what the input-
// error tests run. None when the piece is not in the deck; the edited deck and its output are removed.
struct EditedRun {
  CommandResult result;
  bool wrote_summary = false;
};
std::optional<EditedRun> run_edited_deck(const std::string& file, const std::string& piece, const std::string& replacement) {
  std::ifstream in(fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find(piece) == std::string::npos) return std::nullopt;
  text.replace(text.find(piece), piece.size(), replacement);
  const fs::path dir = fs::temp_directory_path() / ("seatsim_edited_" + fs::path(file).stem().string() + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "deck.yaml") << text;
  EditedRun run{run_seatsim("run " + quoted((dir / "deck.yaml").string()) + " -o " + quoted((dir / "out").string())), false};
  run.wrote_summary = fs::exists(dir / "out" / "summary.json");
  fs::remove_all(dir);
  return run;
}

// Bad input loses nothing and says where: driving a supported node is refused with the key.
TEST(StaticCollapseRun, DrivingASupportedNodeIsAnInputError) {
  const std::optional<EditedRun> r = run_edited_deck("static_portal_collapse.yaml", "    node: 9\n", "    node: 1\n");
  ASSERT_TRUE(r.has_value()) << "the deck's driven node has changed";
  EXPECT_EQ(r->result.exit_code, 2) << r->result.output;
  EXPECT_NE(r->result.output.find("seat.static_collapse.node"), std::string::npos) << r->result.output;
  EXPECT_FALSE(r->wrote_summary);
}

// Springback under displacement control (issue 16 item 6; tests/data/samples/static_cantilever_springback.yaml):
// a 0.5 m cantilever, solid b × d = 20 × 40 mm, E = 200 GPa, elastic–perfectly plastic at σy = 250
// MPa, under a pure end moment (the reference load is 1 N·m, so the limit load is a moment), its tip
// driven down and then back up (then_to).
// Closed form. A uniform moment M bends the beam into a circular arc of the curvature κ that the
// section carries M at, so the tip deflects δ(κ) = (1 − cos κL)/κ. For the rectangle, κ_y =
// 2σy/(E·d) = 0.0625 1/m, M_y = σy·b·d²/6 = EI·κ_y, and past yield M(κ) = M_y·(3/2 − ½·(κ_y/κ)²).
// Driven to κ_max = 3κ_y: M_max = (3/2 − 1/18)·M_y = 1.444·M_y. Unloading is elastic, κ = κ_max −
// (M_max − M)/EI (reverse yield would need a stress change of 2σy, M down to −0.556·M_y), so at
// zero moment κ_p = κ_max − M_max/EI = 14/9·κ_y and the permanent set is δ(κ_p) = 12.150 mm
// (δ_max = 23.420 mm).
// Tolerances. M_max: the section's 8 Gauss points through the depth integrate the elastic–plastic
// stress profile to +0.08 % (0.24094 against 0.24074·b·d²·σy at 3κ_y; +0.10 % measured), hence
// 0.2 %; the permanent set inherits it through M_max/EI (−0.09 % measured), hence 0.2 %. Against
// the FE's own M_max the set is sharper: 16 chords of the arc (1.4e-6) and the λ = 0 crossing
// interpolated linearly in δ between increments (1e-6), hence 1e-5 (2.5e-6 measured). An unloading
// along the plastic tangent, or none, is off by the whole springback (48 %).
TEST(StaticCollapseRun, CantileverUnloadedUnderDisplacementControlKeepsThePermanentSet) {
  const DeckRun run = run_deck((fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / "static_cantilever_springback.yaml").string(),
                               "--no-frames");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  ASSERT_TRUE(run.recording.has_value());
  const sim::Recording& rec = *run.recording;
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  const oracles::BentCantilever beam{200e9, 250e6, 0.02, 0.04, 0.5};
  const double kappa_max = 3 * beam.first_yield_curvature(), M_max = beam.moment(kappa_max);
  // The limit load is the end moment, in N·m (it was reported as 0 N: a resultant of no forces).
  const nlohmann::json summary = nlohmann::json::parse(run.summary);
  const nlohmann::json& c = summary["static_collapse"];
  EXPECT_EQ(c["limit_load_unit"], "N*m");
  EXPECT_NEAR(c["limit_load_N_m"].get<double>(), M_max, 0.002 * M_max);
  EXPECT_FALSE(c.contains("limit_load_N"));
  ASSERT_TRUE(rec.facts.static_collapse.has_value());
  EXPECT_EQ(rec.facts.static_collapse->limit_load_unit, "N*m");
  EXPECT_FALSE(rec.facts.static_collapse->limit_passed);  // unloading is not a limit point
  // The path: 40 increments down to δ(κ_max), 40 back up past the zero-moment point.
  const sim::Channel* lambda = rec.find("seat.static.load_factor");
  const sim::Channel* u = rec.find("seat.static.displacement");
  ASSERT_TRUE(lambda && u);
  ASSERT_EQ(u->values.size(), 81u);
  EXPECT_NEAR(u->values[40], -beam.tip_deflection(kappa_max), 1e-9);
  EXPECT_NEAR(lambda->values[40], M_max, 0.002 * M_max);
  std::optional<double> set;  // the deflection where the moment is zero on the way back
  for (size_t k = 41; k < u->values.size(); ++k)
    if (lambda->values[k - 1] > 0.0 && lambda->values[k] <= 0.0) {
      const double f = lambda->values[k - 1] / (lambda->values[k - 1] - lambda->values[k]);
      set = -(u->values[k - 1] + f * (u->values[k] - u->values[k - 1]));
    }
  ASSERT_TRUE(set.has_value()) << "the moment never returned to zero";
  const double closed_form = beam.permanent_set(kappa_max, M_max);
  EXPECT_NEAR(*set, closed_form, 0.002 * closed_form);
  EXPECT_NEAR(closed_form, 0.012150, 5e-7);
  const double from_fe_moment = beam.permanent_set(kappa_max, lambda->values[40]);
  EXPECT_NEAR(*set, from_fe_moment, 1e-5 * from_fe_moment);
}

// then_to must move the node: a leg to where the last one ended has no increments to take.
TEST(StaticCollapseRun, ThenToRepeatingTheLastDisplacementIsAnInputError) {
  const std::optional<EditedRun> r = run_edited_deck("static_cantilever_springback.yaml", "then_to: [-0.0098945413]",
                                                     "then_to: [-0.0098945413, -0.0098945413]");
  ASSERT_TRUE(r.has_value()) << "the deck's then_to line has changed";
  EXPECT_EQ(r->result.exit_code, 2) << r->result.output;
  EXPECT_NE(r->result.output.find("seat.static_collapse.then_to[1]"), std::string::npos) << r->result.output;
  EXPECT_FALSE(r->wrote_summary);
}

// samples/far25-561-static-forward: the CAMI triple seat under the 14 CFR 25.561 forward 9 g
// ultimate loads of three 170 lb occupants (the reference loads are the ultimate loads). The EAs
// must start stroking at their set loads (2 %: one 0.05 in increment of load change, as the
// dynamic CAMI check), which the ultimate load exceeds (4,590 lbf against 1,400 + 2,800 in the EA
// diagonals), and the stroking seat must still carry the ultimate load (λ ≥ 1) within 3 in.
TEST(StaticCollapseRun, TripleSeatCarriesTheForwardUltimateLoadWhileItsAbsorbersStroke) {
  const DeckRun run = run_deck(sample_deck("far25-561-static-forward"));
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  ASSERT_TRUE(run.recording.has_value());
  const sim::Recording& rec = *run.recording;
  ASSERT_FALSE(rec.facts.diverged) << rec.facts.divergence_message;
  ASSERT_TRUE(rec.facts.static_collapse.has_value());
  EXPECT_GE(rec.facts.static_collapse->limit_load_factor, 1.0);
  const sim::Channel* lambda = rec.find("seat.static.load_factor");
  ASSERT_NE(lambda, nullptr);
  for (const auto& [element, set_load] : {std::pair{"e21", 1400.0}, std::pair{"e24", 2800.0}}) {
    const sim::Channel* stroke = rec.find(std::string("seat.absorber.") + element + ".stroke");
    const sim::Channel* force = rec.find(std::string("seat.absorber.") + element + ".force");
    ASSERT_TRUE(stroke && force) << element;
    const AbsorberOnset o = absorber_onset(*stroke, *force, 1e-5);
    ASSERT_TRUE(o.force_at_onset.has_value()) << element << " never strokes";
    EXPECT_NEAR(*o.force_at_onset, set_load * sim::kPoundForce, 0.02 * set_load * sim::kPoundForce) << element;
    EXPECT_LT(lambda->values[o.sample], 1.0) << element << " strokes only above the ultimate load";
  }
}

}  // namespace
