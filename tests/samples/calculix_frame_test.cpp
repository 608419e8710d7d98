// seatsim's beam against CalculiX's (calculix-ccx, when installed; the test skips otherwise):
// a steel tube cantilever, 0.5 m, 40 × 3 mm, pushed 0.2 m sideways at its tip (40 % of its
// length) by seatsim's static analysis to collapse (displacement control) and by ccx (B32R pipe
// beams, NLGEOM, the tip's displacement prescribed). The load–deflection curves agree within 2 %
// along the whole path: the co-rotational large displacement against an independent code.
//
// Elastic, because that is where CalculiX's beam is a beam. Its B32R elements are expanded into
// 20-node bricks: in the plastic range its plateau lies 10–27 % above the plastic-hinge loads of
// hand calculation, which seatsim meets within 2 % (tests/samples/static_collapse_test.cpp).
// docs/seat-fe.md ("CalculiX") has the numbers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "fe_run_util.h"
#include "sim/core/recording.h"

namespace fe_samples {
namespace {

namespace fs = std::filesystem;

constexpr int kElements = 10;
constexpr double kLength = 0.5, kTipTravel = 0.2;  // m

bool have_ccx() { return std::system("command -v ccx >/dev/null 2>&1") == 0; }

// The cantilever for ccx: quadratic B32R elements (a mid-side node each), pipe section of outer
// radius 20 mm and wall 3 mm, clamped at node 1, the tip node's z displacement prescribed.
std::string ccx_input() {
  std::ostringstream in;
  in << "*HEADING\ncantilever tube\n*NODE\n";
  for (int i = 0; i <= 2 * kElements; ++i) in << i + 1 << ", " << kLength * i / (2 * kElements) << ", 0, 0\n";
  in << "*ELEMENT, TYPE=B32R, ELSET=EALL\n";
  for (int e = 0; e < kElements; ++e) in << e + 1 << ", " << 2 * e + 1 << ", " << 2 * e + 2 << ", " << 2 * e + 3 << "\n";
  const int tip = 2 * kElements + 1;
  in << "*NSET, NSET=NTIP\n" << tip << "\n"
     << "*MATERIAL, NAME=STEEL\n*ELASTIC\n200e9, 0.3\n"
     << "*BEAM SECTION, ELSET=EALL, MATERIAL=STEEL, SECTION=PIPE\n0.02, 0.003\n0, 1, 0\n"
     << "*BOUNDARY\n1, 1, 6\n"
     << "*STEP, NLGEOM, INC=1000\n*STATIC\n0.02, 1.0, 1e-5, 0.02\n"
     << "*BOUNDARY\n" << tip << ", 3, 3, " << kTipTravel << "\n"
     << "*NODE PRINT, NSET=NTIP\nU, RF\n*END STEP\n";
  return in.str();
}

// The same cantilever for seatsim: two-node elements, the tip driven along z.
std::string seatsim_deck() {
  std::ostringstream d;
  d << "title: Cantilever tube, large deflection\nunits: SI\nseat:\n  type: fe\n  name: tube cantilever\n"
    << "  materials:\n    - {name: steel, E: 200 GPa, G: 76.923077 GPa, density: 7850}\n"
    << "  sections:\n    - {name: tube, shape: tube, diameter: 40 mm, thickness: 3 mm}\n  nodes:\n";
  for (int i = 0; i <= kElements; ++i) d << "    - {id: " << i + 1 << ", position: [" << kLength * i / kElements << ", 0, 0]}\n";
  const int orient = kElements + 2, tip = kElements + 1;
  d << "    - {id: " << orient << ", position: [0.25, 1000, 0]}\n  elements:\n";
  for (int i = 0; i < kElements; ++i)
    d << "    - {id: " << i + 1 << ", nodes: [" << i + 1 << ", " << i + 2 << "], section: tube, material: steel, "
      << "reference_node: " << orient << "}\n";
  d << "  supports:\n    - {node: 1}\n    - {node: " << orient << "}\n"
    << "  static_collapse:\n    loads:\n      - {node: " << tip << ", direction: z, force: 1 kN}\n"
    << "    node: " << tip << "\n    direction: z\n    to: " << kTipTravel << "\n    steps: 50\n"
    << "pulse:\n  initial_velocity: [0, 0, 0]\nsolver: {t_end: 1.0, integrator: rk4, dt: 1.0e-3}\n"
    << "output: {print_interval: 0.1, channel_interval: 0.02}\ncriteria: {regulation: none}\n";
  return d.str();
}

struct CurvePoint {
  double displacement, force;  // m, N
};

// (tip z displacement, tip z reaction) of every increment in ccx's .dat file.
std::vector<CurvePoint> read_ccx_curve(const fs::path& dat) {
  std::ifstream in(dat);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex row(R"(\n\s+)" + std::to_string(2 * kElements + 1) + R"(\s+(\S+)\s+(\S+)\s+(\S+))");
  std::vector<double> u, f;
  bool displacements = true;
  for (size_t at = 0; (at = s.find(displacements ? "displacements (vx,vy,vz)" : "forces (fx,fy,fz)", at)) != std::string::npos;) {
    std::smatch m;
    const std::string rest = s.substr(at, 400);
    if (std::regex_search(rest, m, row)) (displacements ? u : f).push_back(std::stod(m[3]));
    at += 10;
    displacements = !displacements;
  }
  std::vector<CurvePoint> curve;
  for (size_t i = 0; i < std::min(u.size(), f.size()); ++i) curve.push_back({u[i], f[i]});
  return curve;
}

double force_at(const std::vector<CurvePoint>& curve, double d) {
  for (size_t i = 1; i < curve.size(); ++i)
    if (curve[i].displacement >= d) {
      const CurvePoint &a = curve[i - 1], &b = curve[i];
      return a.force + (b.force - a.force) * (d - a.displacement) / (b.displacement - a.displacement);
    }
  return NAN;
}

// Tolerance 2 % (the issue's): ccx's pipe section is 0.6 % stiffer than the round tube's
// π/64·(D⁴ − d⁴) (its expansion polygon), which is the whole difference observed (0.49–0.63 %).
// A small-displacement formulation would be off by the geometric stiffening, 10 % at the end of
// the path (the test asserts that it is there).
TEST(CalculixFrame, LargeDeflectionCantileverMatchesCalculix) {
  if (!have_ccx()) GTEST_SKIP() << "ccx (calculix-ccx) is not installed";
  const fs::path dir = fs::temp_directory_path() / ("seatsim_ccx_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tube.inp") << ccx_input();
  std::ofstream(dir / "deck.yaml") << seatsim_deck();
  const int ccx = std::system(("cd " + quoted(dir.string()) + " && ccx tube > ccx.log 2>&1").c_str());
  const std::vector<CurvePoint> reference = read_ccx_curve(dir / "tube.dat");
  const DeckRun run = run_deck((dir / "deck.yaml").string());
  fs::remove_all(dir);
  ASSERT_EQ(ccx, 0);
  ASSERT_GE(reference.size(), 10u);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const sim::Channel* load = run.recording->find("seat.static.load");
  const sim::Channel* travel = run.recording->find("seat.static.displacement");
  ASSERT_NE(load, nullptr);
  ASSERT_NE(travel, nullptr);
  int compared = 0;
  for (size_t k = 1; k < load->values.size(); ++k) {
    const double d = std::abs(travel->values[k]), expected = force_at(reference, d);
    if (std::isnan(expected)) continue;
    EXPECT_NEAR(std::abs(load->values[k]), expected, 0.02 * expected) << "at " << d << " m";
    ++compared;
  }
  EXPECT_GE(compared, 40);
  // Geometric stiffening is there to be checked: the last load is above the linear 3EI/L³·δ by
  // more than 5 % (measured: 10 %), more than the 2 % tolerance.
  const double linear = reference.front().force / reference.front().displacement * reference.back().displacement;
  EXPECT_GT(reference.back().force, 1.05 * linear);
}

}  // namespace
}  // namespace fe_samples
