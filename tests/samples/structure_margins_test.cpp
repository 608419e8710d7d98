// Margins of safety, attachment loads and the structure verdicts through `seatsim run`
// (tests/data/samples/seat_only_margins.yaml: a post whose root stress has a closed form), and
// the warning for an elastic member past yield.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fe_run_util.h"

namespace {

using namespace fe_samples;
namespace fs = std::filesystem;

constexpr double kLoad = 2000.0, kLength = 0.5, kWidth = 0.04, kDepth = 0.02, kE = 200e9;
const double kI = kDepth * kWidth * kWidth * kWidth / 12.0;
const double kRootStress = kLoad * kLength * (kWidth / 2) / kI;  // 187.5 MPa
// The closed form is the small-deflection one. The co-rotated elements turn by up to the tip slope
// θ = P·L²/(2·E·I), so the horizontal load has an axial part P·θ along them: an axial stress P·θ/A
// beside the bending stress, P·θ/A ÷ (P·L·c/I) = θ·I/(A·L·c) = 1.6e-4 of it. Twice that bounds
// what the large-displacement solution may differ by.
const double kTipSlope = kLoad * kLength * kLength / (2 * kE * kI);
const double kGeometricBound = 2 * kTipSlope * kI / (kWidth * kDepth * kLength * (kWidth / 2));

// The deck with each (regex, replacement) applied, in a temporary file.
std::string variant(const std::vector<std::pair<std::string, std::string>>& changes) {
  std::ifstream in(fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / "seat_only_margins.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : changes) {
    const std::string changed = std::regex_replace(text, std::regex(from), to);
    EXPECT_NE(changed, text) << from;
    text = changed;
  }
  const fs::path path = fs::temp_directory_path() / ("seatsim_margins_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

nlohmann::json summary_of(const DeckRun& run) {
  EXPECT_EQ(run.result.exit_code, 0) << run.result.output;
  return run.summary.empty() ? nlohmann::json{} : nlohmann::json::parse(run.summary);
}

const nlohmann::json* verdict(const nlohmann::json& summary, const std::string& id) {
  for (const nlohmann::json& v : summary["verdicts"])
    if (v["id"] == id) return &v;
  return nullptr;
}

TEST(StructureMargins, RootStressAndMarginsMeetTheClosedForm) {
  const nlohmann::json s = summary_of(run_test_deck("seat_only_margins.yaml", "--no-frames"));
  const nlohmann::json& worst = s["structure"]["elements"][0];  // worst first: the root element
  EXPECT_EQ(worst["element"], 1);
  const double sigma = std::abs(worst["stress_Pa"]["value"].get<double>());
  // Hermite end moments are exact for a tip load, and the corner point is the extreme fibre.
  EXPECT_NEAR(sigma, kRootStress, kGeometricBound * kRootStress);
  EXPECT_EQ(worst["stress_Pa"]["end"], "i");
  EXPECT_NEAR(std::abs(worst["stress_Pa"]["y_m"].get<double>()), kWidth / 2, 1e-12);  // the outer fibre
  EXPECT_NEAR(std::abs(worst["strain"]["value"].get<double>()), sigma / kE, 1e-12 * sigma / kE);  // elastic: ε = σ/E
  EXPECT_NEAR(worst["ms_yield"].get<double>(), 250e6 / sigma - 1.0, 1e-12);
  EXPECT_NEAR(worst["ms_ultimate"].get<double>(), 400e6 / sigma - 1.0, 1e-12);
  EXPECT_NEAR(worst["ms_elongation"].get<double>(), 0.2 / (sigma / kE) - 1.0, 1e-9);
  EXPECT_GE(worst["stress_Pa"]["time_s"].get<double>(), 0.01 - 1e-12);  // the load is full from 10 ms
  // The second element's worst fibre is at its lower end, under half the root moment.
  EXPECT_NEAR(std::abs(s["structure"]["elements"][1]["stress_Pa"]["value"].get<double>()), kRootStress / 2,
              kGeometricBound * kRootStress);
  const nlohmann::json* ultimate = verdict(s, "seat.members.ultimate");
  ASSERT_NE(ultimate, nullptr) << s.dump(1);
  EXPECT_EQ((*ultimate)["pass"], true);
  EXPECT_NEAR((*ultimate)["value"].get<double>(), sigma, 1e-9 * sigma);
  EXPECT_EQ((*ultimate)["limit"], 400e6);
  EXPECT_TRUE(s["warnings"].empty()) << s["warnings"].dump(1);  // 187.5 MPa is below the 250 MPa yield
}

TEST(StructureMargins, AFittingOverItsAllowableFailsTheAttachmentRequirement) {
  const nlohmann::json s = summary_of(run_test_deck("seat_only_margins.yaml", "--no-frames"));
  const nlohmann::json& foot = s["structure"]["attachments"][0];
  EXPECT_EQ(foot["name"], "node 1");
  EXPECT_NEAR(foot["peak_N"].get<double>(), kLoad, 1e-6 * kLoad);  // the load on the fitting is the tip load
  EXPECT_NEAR(foot["force_S_N"][0].get<double>(), kLoad, 1e-6 * kLoad);  // pulled along +x, as the post is
  EXPECT_NEAR(foot["ms"].get<double>(), 1500.0 / (1.33 * kLoad) - 1.0, 1e-6);
  const nlohmann::json* attach = verdict(s, "seat.attachments");  // regulation none: the check's own key
  ASSERT_NE(attach, nullptr);
  EXPECT_EQ((*attach)["pass"], false);  // a failure outweighs the support without an allowable (node 4)
  EXPECT_NEAR((*attach)["value"].get<double>(), 1.33 * kLoad, 1e-5 * kLoad);
  EXPECT_NE((*attach)["note"].get<std::string>().find("node 4"), std::string::npos) << (*attach)["note"];
  EXPECT_EQ(s["verdict"], "fail");
  EXPECT_EQ(s["pass"], false);
}

TEST(StructureMargins, TheFailedRequirementIsAFailedJUnitCaseAndExitsOneWhenAsked) {
  const fs::path out = fs::temp_directory_path() / ("seatsim_margins_junit_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string deck = (fs::path(SEATSIM_TEST_DATA_DIR) / "samples" / "seat_only_margins.yaml").string();
  const CommandResult r = run_seatsim("--quiet run " + quoted(deck) + " -o " + quoted(out.string()) +
                                      " --no-frames --fail-on-criteria");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  std::ifstream in(out / "junit.xml");
  const std::string junit((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(junit.find("<testsuite name=\"requirements\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"seat.attachments\">\n      <failure message=\"14 CFR 25.785(f)(3): Every seat attachment holds"),
            std::string::npos)
      << junit;
  EXPECT_NE(junit.find("value 2.6600 kN, limit 1.5000 kN"), std::string::npos) << junit;  // the value is in the message
  fs::remove_all(out);
}

TEST(StructureMargins, AllAttachmentsWithinTheirAllowablesPass) {
  // 1.33 × 2 kN = 2.66 kN ≤ 3 kN; the orientation node carries nothing; the elastic post springs
  // back within its 1 mm limit: every requirement is assessed, so the run passes.
  const std::string deck = variant({{R"(\{node: 4\})", "{node: 4, allowable_load: 1 kN}"},
                                    {"allowable_load: 1500 N", "allowable_load: 3 kN"},
                                    {"  loads:\n", "  permanent_set:\n    points:\n      - {name: post top, node: 3, limit: 1 mm}\n  loads:\n"}});
  const nlohmann::json s = summary_of(run_deck(deck, "--no-frames"));
  EXPECT_EQ((*verdict(s, "seat.attachments"))["pass"], true) << s["verdicts"].dump(1);
  EXPECT_EQ(s["verdict"], "pass") << s["verdicts"].dump(1);
  EXPECT_EQ(s["pass"], true);
  fs::remove(deck);
}

TEST(StructureMargins, MissingAllowablesAreNotAssessedNeverPass) {
  const std::string deck = variant({{R"(      allowables: \{[^}]*\}\n)", ""}});
  const nlohmann::json s = summary_of(run_deck(deck, "--no-frames"));
  const nlohmann::json* ultimate = verdict(s, "seat.members.ultimate");
  ASSERT_NE(ultimate, nullptr);
  EXPECT_TRUE((*ultimate)["pass"].is_null());
  EXPECT_NE((*ultimate)["note"].get<std::string>().find("elements 1 and 2 have no ultimate strength"), std::string::npos)
      << (*ultimate)["note"];
  EXPECT_TRUE(s["structure"]["elements"][0]["ms_ultimate"].is_null());
  EXPECT_EQ(s["pass"], false);  // a fitting fails here; without it the run would be "incomplete", not a pass
  fs::remove(deck);
}

TEST(StructureMargins, AnElasticMemberPastYieldIsAWarning) {
  const std::string deck = variant({{R"(\[0\.01, 2000\])", "[0.01, 3000]"}});  // 281 MPa > 250 MPa
  const DeckRun run = run_deck(deck, "--no-frames");
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["warnings"].size(), 1u) << s["warnings"].dump(1);
  const nlohmann::json& w = s["warnings"][0];
  EXPECT_EQ(w["id"], "seat.elastic_past_yield");
  EXPECT_EQ(w["where"], "element 1");
  EXPECT_NEAR(w["ratio"].get<double>(), 1.5 * kRootStress / 250e6, 1.5 * kGeometricBound * kRootStress / 250e6);
  EXPECT_NE(run.result.output.find("warning: element 1 (steel, declared elastic) carries 281."), std::string::npos)
      << run.result.output;
  fs::remove(deck);
}

// Springback (tests/data/samples/seat_only_springback.yaml): a bilinear bar pulled to 300 MPa
// keeps L·(σ − σy)/H of plastic elongation once unloaded, H = E·Et/(E − Et); the unloading is
// elastic, so the closed form is exact up to the solver's tolerance (1e-8 of the forces).
TEST(Springback, APlasticBarKeepsItsPlasticElongation) {
  const nlohmann::json s = summary_of(run_test_deck("seat_only_springback.yaml", "--no-frames"));
  const double E = 200e9, Et = 2e9, H = E * Et / (E - Et), L = 0.5, sigma = 30e3 / 1e-4;
  const double set = L * (sigma - 250e6) / H;  // 12.375 mm
  const nlohmann::json& end = s["structure"]["permanent_set"][0];
  EXPECT_EQ(end["name"], "bar end");
  EXPECT_NEAR(end["displacement_S_m"][0].get<double>(), set, 1e-8 * set);
  EXPECT_NEAR(end["value_m"].get<double>(), set, 1e-8 * set);
  EXPECT_NEAR(std::abs(end["displacement_S_m"][1].get<double>()), 0.0, 1e-12);
  // The middle node keeps half of it (uniform plastic strain), reported without a limit.
  const nlohmann::json& middle = s["structure"]["permanent_set"][1];
  EXPECT_NEAR(middle["value_m"].get<double>(), set / 2, 1e-8 * set);
  EXPECT_TRUE(middle["limit_m"].is_null());
  const nlohmann::json* c8 = verdict(s, "seat.permanent_set");  // regulation none: the check's own key
  ASSERT_NE(c8, nullptr);
  EXPECT_EQ((*c8)["pass"], false);  // 12.4 mm against the 10 mm limit
  EXPECT_NEAR((*c8)["value"].get<double>(), set, 1e-8 * set);
  EXPECT_EQ((*c8)["limit"], 0.01);
}

// An elastic post springs back to where it started; without seat.permanent_set the requirement is
// listed as not assessed where the rule asks for it (25.562(c)(8)), and not listed where it does not.
TEST(Springback, AnElasticPostComesBackAndUndeclaredPointsAreNotAssessed) {
  const std::string deck = variant({{"  loads:\n", "  permanent_set:\n    points:\n      - {name: post top, node: 3, limit: 1 mm}\n  loads:\n"}});
  const nlohmann::json s = summary_of(run_deck(deck, "--no-frames"));
  const nlohmann::json& top = s["structure"]["permanent_set"][0];
  EXPECT_LT(top["value_m"].get<double>(), 1e-9);  // the loaded tip moved 3.9 mm
  EXPECT_EQ((*verdict(s, "seat.permanent_set"))["pass"], true);
  fs::remove(deck);
  const nlohmann::json plain = summary_of(run_test_deck("seat_only_margins.yaml", "--no-frames"));
  EXPECT_EQ(verdict(plain, "seat.permanent_set"), nullptr);
  const std::string part25 = variant({{"criteria: \\{regulation: none\\}", "criteria: {regulation: far25.562}"}});
  const nlohmann::json asked = summary_of(run_deck(part25, "--no-frames"));
  fs::remove(part25);
  const nlohmann::json* c8 = verdict(asked, "25.562(c)(8)");
  ASSERT_NE(c8, nullptr) << asked["verdicts"].dump(1);
  EXPECT_TRUE((*c8)["pass"].is_null());
  EXPECT_NE((*c8)["note"].get<std::string>().find("seat.permanent_set"), std::string::npos);
  EXPECT_EQ((*verdict(asked, "25.562(c)(7)"))["requirement"], "14 CFR 25.562(c)(7)");
}

}  // namespace
