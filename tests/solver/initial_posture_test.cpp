// The Hybrid III 50th in the source's initial position (madymo-hybrid3.md §13), built by the
// solver from the default H3 sample deck: the head and chest mass-centre points of the assembled
// tree match the digest's values. The occupant-data test checks the same numbers on a hand-made
// rigid chain; this one goes through build_model, the joint frames and forward kinematics.
#include <gtest/gtest.h>

#include <string>

#include "sim/deck/load_deck.h"
#include "sim/multibody/kinematics.h"
#include "sim/solver/build_model.h"
#include "sim/solver/occupant_builder.h"

namespace sim::solver {
namespace {

int body(const Model& m, const std::string& name) {
  for (int b = 0; b < m.tree.nbody; ++b)
    if (m.tree.body_name[b] == name) return b;
  ADD_FAILURE() << "no body " << name;
  return 0;
}

TEST(Hybrid3InitialPosture, HeadMassCentreMatchesTheDigest) {
  const Model m = build_model(load_deck(std::string(SEATSIM_SOURCE_DIR) + "/samples/hybrid3-ford-sled-mid/deck.yaml"));
  mb::VecX q, v;
  initial_configuration(m, q, v);
  mb::TreeData d(m.tree);
  mb::forward_kinematics(m.tree, q, v, d);
  // The deck puts the H-point at the MADYMO origin with the sled frame = the inertial frame at t = 0.
  const int head = body(m, "driver.head");
  const Eigen::Vector3d p_WHcm = d.X_WB[head].R() * m.tree.body_inertia[head].mass_centre() + d.X_WB[head].p();
  // The digest's value is rounded to 0.1 mm from 1 mm input data: 1e-4 m (the same tolerance as
  // the rigid-chain test).
  EXPECT_NEAR(p_WHcm.x(), -0.1717, 1e-4);
  EXPECT_NEAR(p_WHcm.y(), 0.0, 1e-9);
  EXPECT_NEAR(p_WHcm.z(), 0.6519, 1e-4);
}

}  // namespace
}  // namespace sim::solver
