// The dynamic seat (seat.coupling: dynamic): lumped masses, explicit central differences in
// substeps of the occupant step, the seat's weight and the sled frame's d'Alembert load, and the
// occupants' loads held over each step (sim/solver/dynamics.cpp, advance_seat). Checked against
// closed forms on a steel tube post (tests/data/samples/dynamic_*.yaml) and for convergence in the
// step on the helicopter sample, whose massless seat was not converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

#include "fe_run_util.h"
#include "oracles/rigid_plastic_stroke.h"
#include "sim/core/recording.h"

namespace fe_samples {
namespace {

// The tube post of the decks: steel, 40 × 3 mm, 0.5 m, four (or two) elements.
constexpr double kE = 200e9, kRho = 7850.0, kL = 0.5, kD = 0.040, kT = 0.003, kG = 9.80665;
const double kArea = M_PI / 4.0 * (kD * kD - (kD - 2 * kT) * (kD - 2 * kT));
const double kEI = kE * M_PI / 64.0 * (std::pow(kD, 4) - std::pow(kD - 2 * kT, 4));

// Tip deflection of a cantilever of length L under a point force P at distance a from the root:
// P·a²·(3L − a)/(6EI) (Euler–Bernoulli; the Hermite elements are exact for nodal loads).
double tip_deflection(double P, double a) { return P * a * a * (3.0 * kL - a) / (6.0 * kEI); }

// The lumped masses of n equal elements along the post plus `tip` kg at its end: (position from
// the root, mass) of each free node, as the FE model lumps them (ρ·A·l/2 to each end).
std::vector<std::pair<double, double>> lumped_masses(int n, double tip) {
  const double m_e = kRho * kArea * kL / n;
  std::vector<std::pair<double, double>> nodes;
  for (int i = 1; i <= n; ++i) nodes.push_back({kL * i / n, i < n ? m_e : 0.5 * m_e + tip});
  return nodes;
}

// Rayleigh's effective mass of the post's fundamental at its tip: Σ mᵢ·φᵢ² over the lumped masses,
// φ the static tip-load shape normalised to 1 at the tip.
double effective_mass(int n, double tip) {
  double m_eff = 0.0;
  for (const auto& [z, m] : lumped_masses(n, tip)) {
    const double phi = tip_deflection(1.0, z) / tip_deflection(1.0, kL);
    m_eff += m * phi * phi;
  }
  return m_eff;
}

// The recording of a tests/data/samples deck run to its end, or none (the failure reported).
std::optional<sim::Recording> recorded(const std::string& file) {
  DeckRun run = run_test_deck(file);
  EXPECT_EQ(run.result.exit_code, 0) << run.result.output;
  return run.result.exit_code == 0 ? std::move(run.recording) : std::nullopt;
}

const sim::Channel& channel(const sim::Recording& rec, const std::string& name) {
  const sim::Channel* c = rec.find(name);
  if (!c) throw std::runtime_error("no channel " + name);
  return *c;
}

// Times where c crosses `level`, linearly interpolated between samples.
std::vector<double> crossings(const sim::Channel& c, const std::vector<double>& t, double level) {
  std::vector<double> out;
  for (size_t i = 1; i < c.values.size(); ++i) {
    const double a = c.values[i - 1] - level, b = c.values[i] - level;
    if (a * b < 0.0) out.push_back(t[i - 1] + a / (a - b) * (t[i] - t[i - 1]));
  }
  return out;
}

// A 100 N side load applied over 10 µs to the top of the post carrying 20 kg: the top swings
// between 0 and 2·x_st, x_st = P·L³/3EI, at the period of a cantilever with a tip mass,
// T = 2π·√(M_eff/k) with k = 3EI/L³ and M_eff = Σ mᵢ·φᵢ² over the lumped masses, φ the static
// shape (Rayleigh; the beam is 7 % of the tip mass, so the shape error is second order: < 0.1 %).
// Tolerances: the period 0.3 % (Rayleigh's bound and 0.1 ms sampling, interpolated); the swing 1 %
// (the central difference does not dissipate; the 10 µs rise is 2·10⁻⁴ of the period). A seat
// without its masses' inertia (the quasi-static coupling) would not swing at all.
TEST(DynamicSeat, PostWithATipMassSwingsAtItsPeriod) {
  const std::optional<sim::Recording> run = recorded("dynamic_post_step.yaml");
  ASSERT_TRUE(run.has_value());
  const sim::Recording& rec = *run;
  const sim::Channel& x = channel(rec, "seat.node.n5.displacement.x");
  const double k = 3.0 * kEI / std::pow(kL, 3), x_static = 100.0 / k;
  const double period = 2.0 * M_PI * std::sqrt(effective_mass(4, 20.0) / k);
  const std::vector<double> cross = crossings(x, rec.time, x_static);  // at T/4, 3T/4, 5T/4, ...
  ASSERT_GE(cross.size(), 3u);
  EXPECT_NEAR(cross[2] - cross[0], period, 0.003 * period);
  EXPECT_NEAR(*std::max_element(x.values.begin(), x.values.end()), 2.0 * x_static, 0.01 * x_static);
  EXPECT_NEAR(*std::min_element(x.values.begin(), x.values.end()), 0.0, 0.01 * x_static);
}

// The post on a sled stopping at a 5 g half-sine over 0.3 s, damped at 30 % of critical: at the
// pulse's peak (0.15 s) its top has leaned forward as the d'Alembert loads m·a on the lumped
// masses bend it, x = Σ tip_deflection(m·a, z), times the forced response of the damped
// fundamental at the pulse's frequency (r = 0.088: ×1.0049, a phase lag of 0.053 rad at the
// pulse's crest) and the 20 kg weight's P-δ amplification 1/(1 − P/P_cr) = 1.0017. Tolerance
// 0.5 %: what is left of the start transient (e^(−ζω·t) = 0.4 % at 0.15 s, of an amplitude of
// r·x) and the higher modes. A lost or reversed inertial load is off by 100 % or 200 %.
TEST(DynamicSeat, SledDecelerationBendsThePostByItsMassesInertia) {
  const std::optional<sim::Recording> run = recorded("dynamic_post_sled.yaml");
  ASSERT_TRUE(run.has_value());
  const sim::Recording& rec = *run;
  const sim::Channel& x = channel(rec, "seat.node.n5.displacement.x");
  const double a = 5.0 * kG;
  double x_quasi_static = 0.0;
  for (const auto& [z, m] : lumped_masses(4, 20.0)) x_quasi_static += tip_deflection(m * a, z);
  const double k = 3.0 * kEI / std::pow(kL, 3), omega = std::sqrt(k / effective_mass(4, 20.0)), zeta = 72.0 / (2.0 * omega);
  const double r = (M_PI / 0.3) / omega;
  const double forced = std::cos(std::atan2(2.0 * zeta * r, 1.0 - r * r)) /
                        std::sqrt(std::pow(1.0 - r * r, 2) + std::pow(2.0 * zeta * r, 2));
  const double p_delta = 1.0 / (1.0 - 20.0 * kG / (M_PI * M_PI * kEI / (4.0 * kL * kL)));
  const double expected = x_quasi_static * forced * p_delta;
  const size_t at_crest = static_cast<size_t>(std::lround(0.15 / 1e-3));
  ASSERT_LT(at_crest, x.values.size());
  EXPECT_NEAR(x.values[at_crest], expected, 0.005 * expected);
}

// Both couplings on a slowly loaded seat (issue 7, item 8: "show on a slowly loaded case that
// both views agree"): the post's top force raised to 1 kN by a half cosine over 0.5 s, ten of its
// periods, with 5 % damping (c = 12 1/s). The dynamic seat follows the quasi-static one within:
// the lag of a damped oscillator on a ramp, 2ζ/ω = 0.85 ms of the rise (0.27 % of the final
// deflection at the steepest point); the 20 kg weight's P-δ on the dynamic seat only (0.17 %); the
// rise's dynamic amplification (ω_load/ω)² = 2·10⁻⁴. (The quasi-static seat-only solve is converged
// to 1e-8 of its load since issue 16 item 4; it accepted a 1 N residual before, 0.1 %.)
// Tolerance 1 % of the final deflection at every sample. A dynamic seat that lost its loads, or a
// quasi-static one that kept its masses, would differ by 100 %.
TEST(DynamicSeat, SlowlyLoadedPostAgreesWithTheQuasiStaticSeat) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seatsim_slow_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "samples" / "dynamic_post_step.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string ramp = "[";
  for (int i = 0; i <= 500; ++i) {  // 1 ms pieces: each kink of the table's slope excites the post a little
    const double t = 0.5 * i / 500.0;
    ramp += (i ? ", [" : "[") + std::to_string(t) + ", " + std::to_string(500.0 * (1.0 - std::cos(M_PI * t / 0.5))) + "]";
  }
  ramp += "]";
  std::string deck = std::regex_replace(text.str(), std::regex(R"(force: \[\[0, 0\], \[1\.0e-5, 100\]\])"), "force: " + ramp);
  deck = std::regex_replace(deck, std::regex("t_end: 0.12"), "t_end: 0.5");
  deck = std::regex_replace(deck, std::regex("channel_interval: 1.0e-4"), "channel_interval: 1.0e-3");
  const std::string dynamic = std::regex_replace(deck, std::regex("\n  coupling: dynamic"), "\n  coupling: dynamic\n  mass_damping: 12");
  const std::string quasi_static = std::regex_replace(deck, std::regex("\n  coupling: dynamic"), "\n  coupling: quasi_static");
  ASSERT_NE(dynamic, quasi_static);
  std::ofstream(dir / "dynamic.yaml") << dynamic;
  std::ofstream(dir / "quasi_static.yaml") << quasi_static;
  const DeckRun dyn = run_deck((dir / "dynamic.yaml").string());
  const DeckRun qs = run_deck((dir / "quasi_static.yaml").string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(dyn.result.exit_code, 0) << dyn.result.output;
  ASSERT_EQ(qs.result.exit_code, 0) << qs.result.output;
  const sim::Channel& x_dyn = channel(*dyn.recording, "seat.node.n5.displacement.x");
  const sim::Channel& x_qs = channel(*qs.recording, "seat.node.n5.displacement.x");
  ASSERT_EQ(x_dyn.values.size(), x_qs.values.size());
  const double final = x_qs.values.back();
  EXPECT_NEAR(final, 1000.0 / (3.0 * kEI / std::pow(kL, 3)), 0.005 * final);  // the quasi-static end: P·L³/3EI
  for (size_t k = 0; k < x_qs.values.size(); ++k) EXPECT_NEAR(x_dyn.values[k], x_qs.values[k], 0.01 * final) << "sample " << k;
}

// A horizontal cantilever carrying 5 kg at its tip, no load, no pulse: the seat starts at rest in
// equilibrium with its weight (sim::solver::equilibrate_seat), so the tip sits at its static sag
// −Σ tip_deflection(m·g, x) from the first sample and stays there. Tolerance 10⁻³ of the sag: the
// equilibrium solve's residual floor; a seat started undeflected would swing by 2 × the sag.
TEST(DynamicSeat, StartsAtRestInEquilibriumWithItsWeight) {
  const std::optional<sim::Recording> run = recorded("dynamic_cantilever_weight.yaml");
  ASSERT_TRUE(run.has_value());
  const sim::Channel& z = channel(*run, "seat.node.n3.displacement.z");
  double sag = 0.0;
  for (const auto& [x, m] : lumped_masses(2, 5.0)) sag -= tip_deflection(m * kG, x);
  for (double value : z.values) EXPECT_NEAR(value, sag, 1e-3 * std::abs(sag));
}

// A dynamic seat on a flat-plateau absorber (issue 16 item 3): 83 kg on a crash tube stroking at
// 8,902 N with no hardening, a 37 g / 68 ms triangle (tests/data/samples/dynamic_crash_tube.yaml).
// Its stroking tangent is 0, and the stable step from the tangent alone was infinite: the seat took
// no substeps and froze at 0.07 mm from 15 ms. Without gravity the closed form gives 0.2063 m; with
// 1 g along the stroke (a_c = F/m − g) 0.2231 m — the 0.2235 m that issue 16 quotes "without
// gravity" is the latter (0.2 % from it), the former being 8 % less.
// Tolerance 0.5 %: the tube's elastic phase (k = 1e9 N/m, ω = 3471 rad/s) leaves the mass a
// velocity of at most 2·j/ω² at the onset (j = A/t_p the pulse's jerk): 1.8 mm/s, 0.1 mm of stroke
// by 68 ms (0.05 %); the sampling of the 1 ms channel at 68 ms is exact.
TEST(DynamicSeat, MassOnAFlatCrashTubeStrokesAsTheRigidPlasticClosedForm) {
  const double m = 83.0, F = 8902.0, A = 37.0 * kG, T = 0.068;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seatsim_tube_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "samples" / "dynamic_crash_tube.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string with_gravity = std::regex_replace(text.str(), std::regex("environment: \\{gravity: 0\\}"), "environment: {gravity: 1 g}");
  ASSERT_NE(with_gravity, text.str()) << "the deck's environment line has changed";
  std::ofstream(dir / "gravity.yaml") << with_gravity;
  const DeckRun weightless = run_test_deck("dynamic_crash_tube.yaml");
  const DeckRun weighted = run_deck((dir / "gravity.yaml").string());
  std::filesystem::remove_all(dir);
  for (const auto& [run, g] : {std::pair{&weightless, 0.0}, std::pair{&weighted, kG}}) {
    ASSERT_EQ(run->result.exit_code, 0) << run->result.output;
    const sim::Channel& stroke = channel(*run->recording, "seat.absorber.e1.stroke");
    const size_t at_T = static_cast<size_t>(std::lround(T / 1e-3));
    ASSERT_LT(at_T, stroke.values.size());
    ASSERT_NEAR(run->recording->time[at_T], T, 1e-9);
    const double expected = oracles::triangle_pulse_stroke(A, T, F / m - g);
    EXPECT_NEAR(stroke.values[at_T], expected, 0.005 * expected) << "gravity " << g;
  }
  EXPECT_NEAR(oracles::triangle_pulse_stroke(A, T, F / m), 0.2063, 5e-5);
  EXPECT_NEAR(oracles::triangle_pulse_stroke(A, T, F / m - kG), 0.2231, 5e-5);
}

// The helicopter sample (a dynamic seat since session 5) at its deck's dt_max and at half of it:
// the crash tube's stroke and the lumbar peak agree. The massless seat gave 140 mm at 0.1 ms and
// bottomed (254 mm) at 0.05 ms. Measured: 30.4 / 30.6 mm and 12.44 / 12.45 kN. Tolerances 2 % and
// 1 %: the occupants' loads held over a step, an O(h) staggering error.
TEST(DynamicSeat, HelicopterSampleIsConvergedInTheStep) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seatsim_heli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(sample_deck("helicopter-troop-seat"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string halved = std::regex_replace(text.str(), std::regex("dt_max: 1.0e-4"), "dt_max: 5.0e-5");
  ASSERT_NE(halved, text.str()) << "the sample's dt_max line has changed";
  std::ofstream(dir / "deck.yaml") << halved;
  const DeckRun coarse = run_deck(sample_deck("helicopter-troop-seat"));
  const DeckRun fine = run_deck((dir / "deck.yaml").string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(coarse.result.exit_code, 0) << coarse.result.output;
  ASSERT_EQ(fine.result.exit_code, 0) << fine.result.output;
  const auto peak = [](const sim::Recording& rec, const std::string& name) {
    const sim::Channel& c = channel(rec, name);
    double p = 0.0;
    for (double v : c.values) p = std::max(p, std::abs(v));
    return p;
  };
  const double stroke = peak(*fine.recording, "seat.absorber.e11.stroke");
  const double lumbar = peak(*fine.recording, "trooper.lumbar.force.z");
  EXPECT_GT(stroke, 0.01);  // it strokes
  EXPECT_NEAR(peak(*coarse.recording, "seat.absorber.e11.stroke"), stroke, 0.02 * stroke);
  EXPECT_NEAR(peak(*coarse.recording, "trooper.lumbar.force.z"), lumbar, 0.01 * lumbar);
  // The seated occupant's contact loads at t = 0 (the report's 1 g preload table) carry its
  // weight, 729.5 N, less what the harness takes (the quasi-static seat: 626 N). The dynamic seat
  // once recorded them with the sled frozen, against the occupant's 9.1 m/s: 20.6 kN.
  double preload = 0.0;
  for (const auto& [contact, load] : coarse.recording->facts.initial_loads) preload += load;
  EXPECT_GT(preload, 0.5 * 729.5);
  EXPECT_LT(preload, 1.1 * 729.5);
}

// The troop seat judged (issue 17 item 6): 14 CFR 27.562(c), and the MIL-S-85510 rows the deck
// adds: the seat pan (node 9) and the occupant against 14.5 G, the crash tube's stroke against the
// 12 in a cabin seat must have (the tube has 10 in: a fail) and against bottoming, and the DRI
// of the seat pan, reported. Each verdict's value is the run's own criterion or channel.
TEST(DynamicSeat, HelicopterSampleIsJudgedForDecelerationStrokeAndDri) {
  const DeckRun run = run_deck(sample_deck("helicopter-troop-seat"));
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const nlohmann::json s = nlohmann::json::parse(run.summary);
  EXPECT_EQ(s["rule"], "14 CFR 27.562(c)");
  EXPECT_EQ(s["verdict"], "fail");
  std::map<std::string, nlohmann::json> v;
  for (const nlohmann::json& x : s["verdicts"]) v[x["id"]] = x;
  const auto criterion = [&](const std::string& id) {
    for (const sim::CriterionResult& c : run.recording->criteria)
      if (c.occupant == "trooper" && c.id == id) return c;
    throw std::runtime_error("no criterion " + id);
  };
  const nlohmann::json& lumbar = v.at("trooper.27.562(c)(7)");
  EXPECT_EQ(lumbar["status"], "fail");  // 12.4 kN against 1,500 lb (docs/validation.md 3)
  EXPECT_EQ(lumbar["value"].get<double>(), criterion("lumbar_load").value);
  const nlohmann::json& pan = v.at("trooper.mil-s-85510/seat-pan-deceleration");
  EXPECT_NEAR(pan["limit"].get<double>(), 14.5 * sim::kStandardGravity, 1e-12);
  EXPECT_EQ(pan["value"].get<double>(), criterion("seat_pan_accel_z").value);
  EXPECT_EQ(criterion("seat_pan_accel_z").channel, "trooper.seat_pan.accel.z");
  EXPECT_EQ(v.at("trooper.mil-s-85510/occupant-deceleration")["value"].get<double>(), criterion("pelvis_accel_z").value);
  const nlohmann::json& available = v.at("mil-s-85510/stroke-available");
  EXPECT_EQ(available["status"], "fail");
  EXPECT_EQ(available["value"].get<double>(), 0.254);  // the deck's max_stroke
  EXPECT_NEAR(available["limit"].get<double>(), 12.0 * 0.0254, 1e-15);
  const nlohmann::json& used = v.at("mil-s-85510/stroke-used");
  EXPECT_EQ(used["status"], "pass");
  const sim::Channel& stroke = channel(*run.recording, "seat.absorber.e11.stroke");
  // The channel as recording.json keeps it (ten digits): the same stroke.
  const double peak = *std::max_element(stroke.values.begin(), stroke.values.end());
  EXPECT_NEAR(used["value"].get<double>(), peak, 1e-9 * peak);
  const nlohmann::json& dri = v.at("trooper.mil-s-85510/dri");
  EXPECT_EQ(dri["status"], "reported");
  EXPECT_TRUE(dri["pass"].is_null());
  EXPECT_EQ(dri["value"].get<double>(), criterion("dri").value);
  EXPECT_GT(criterion("dri").value, 1.0);
}

// A dynamic seat needs mass on every free node: a node joined only by an absorber has none, and
// the deck is refused by `check` and by `run`, naming the node (exit code 2), with nothing written.
TEST(DynamicSeat, AMasslessFreeNodeIsAnInputError) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seatsim_massless_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(std::filesystem::path(SEATSIM_TEST_DATA_DIR) / "samples" / "dynamic_post_step.yaml");
  std::stringstream text;
  text << in.rdbuf();
  // Element 4 becomes an absorber, and the tip node loses its point mass: nothing gives it mass.
  std::string deck = std::regex_replace(text.str(), std::regex(", mass: 20, record: true"), "");
  deck = std::regex_replace(deck, std::regex("  supports:"),
                            "  absorbers:\n    - {element: 4, type: constant, load: 5000}\n  supports:");
  deck = std::regex_replace(deck, std::regex("    - \\{node: 5, direction.*\n"), "");
  std::ofstream(dir / "deck.yaml") << deck;
  const CommandResult checked = run_seatsim("check " + quoted((dir / "deck.yaml").string()));
  const CommandResult r = run_seatsim("run " + quoted((dir / "deck.yaml").string()) + " -o " + quoted((dir / "out").string()) +
                                      " --no-frames --no-report");
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "recording.json"));
  std::filesystem::remove_all(dir);
  for (const CommandResult& c : {checked, r}) {
    EXPECT_EQ(c.exit_code, 2) << c.output;
    EXPECT_NE(c.output.find("seat.nodes"), std::string::npos) << c.output;
    EXPECT_NE(c.output.find("node 5 has none"), std::string::npos) << c.output;
  }
}

}  // namespace
}  // namespace fe_samples
