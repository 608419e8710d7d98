#pragma once
// Helpers of the solver-level tests: a deck written to a temporary folder, run through
// load_deck -> build_model -> simulate, and the seatsim executable run on a deck.
#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/core/recording.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"
#include "sim/solver/simulate.h"

namespace solver_test {

namespace fs = std::filesystem;

// A fresh folder of its own for one test (removed first if a previous run left it).
inline fs::path fresh_dir(const std::string& name) {
  // One folder per process: ctest runs every test in its own process, two at a time with -j2.
  const fs::path dir = fs::path(testing::TempDir()) / ("seatsim_solver_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline fs::path write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An occupant's `segments:` entries (indented for model.segments): three segments on a ball joint
// and a hinge with springs and dampers at rest, off-centre masses.
inline constexpr const char* kThreeLinkSegments =
    R"(        - {name: pelvis, parent: ~, mass: 20, com: [0.01, 0, 0], inertia: [0.2, 0.15, 0.2],
           ellipsoids: [{name: pelvis, semi_axes: [0.12, 0.16, 0.1]}]}
        - name: torso
          parent: pelvis
          mass: 30
          com: [0, 0, 0.2]
          inertia: [0.8, 0.7, 0.4]
          joint: {name: lumbar, type: ball, in_parent: [0, 0, 0.1], resistance: {model: linear, stiffness: 200, damping: 5}}
        - name: head
          parent: torso
          mass: 4.5
          com: [0, 0, 0.1]
          inertia: [0.02, 0.025, 0.015]
          joint: {name: neck, type: hinge, axis: [0, 1, 0], in_parent: [0, 0, 0.45], resistance: {model: linear, stiffness: 50, damping: 1}}
)";

// The whole pipeline on a deck file.
inline sim::Recording run_deck(const fs::path& deck) {
  const sim::DeckSpec spec = sim::load_deck(deck);
  const sim::solver::Model model = sim::solver::build_model(spec);
  return sim::solver::simulate(model);
}

// Writes `text` as <fresh dir>/<name>.yaml and runs it.
inline sim::Recording run_deck_text(const std::string& name, const std::string& text) {
  return run_deck(write_text(fresh_dir(name) / (name + ".yaml"), text));
}

// A channel that must exist (throws, so the test fails with its name, if it does not).
inline const sim::Channel& channel(const sim::Recording& r, const std::string& name) {
  const sim::Channel* c = r.find(name);
  if (!c) throw std::runtime_error("no channel '" + name + "'");
  return *c;
}

// Largest |value| of a channel (its scale, for relative comparisons).
inline double max_abs(const sim::Channel& c) {
  double m = 0.0;
  for (double v : c.values) m = std::max(m, std::abs(v));
  return m;
}

// The snapshot body of an occupant's segment (throws when absent).
inline const sim::SnapBody& body(const sim::Snapshot& s, const std::string& name, int occupant = 0) {
  for (const sim::SnapBody& b : s.bodies)
    if (b.name == name && b.occupant == occupant) return b;
  throw std::runtime_error("no body '" + name + "' in the snapshot");
}

// A point of W in the sled frame S of that snapshot.
inline Eigen::Vector3d in_sled(const sim::Snapshot& s, const Eigen::Vector3d& p_W) { return s.R_WS.transpose() * (p_W - s.p_WS); }

struct ExeResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `seatsim ARGS` (ARGS already quoted as needed), capturing its output.
inline ExeResult run_seatsim(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string("\"") + SEATSIM_EXE + "\" " + args + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  ExeResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_text(log);
  return r;
}

// A number printed with every digit, so a value converted to another unit and read back is the
// same double to round-off.
inline std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace solver_test

namespace solver_test {

// The support function of a snapshot ellipsoid: the largest d·x over its surface (d unit).
inline double extent(const sim::SnapEllipsoid& e, const Eigen::Vector3d& d) {
  return d.dot(e.p_WE) + (e.semi_axes.asDiagonal() * (e.R_WE.transpose() * d)).norm();
}

// The lowest point (min z in W) of an occupant's ellipsoids whose names pass `keep`.
template <class Keep>
double lowest_z(const sim::Snapshot& s, Keep keep) {
  double z = 1e300;
  for (const sim::SnapEllipsoid& e : s.ellipsoids)
    if (keep(e.name)) z = std::min(z, -extent(e, Eigen::Vector3d(0, 0, -1)));
  return z;
}

}  // namespace solver_test
