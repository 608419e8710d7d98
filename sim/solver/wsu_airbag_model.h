#pragma once
// The Wayne State airbag of the HSRI supplement (sim/airbag/wsu_bag.h) as the solver holds it: the
// model fixed in the sled frame S, and what one evaluation found (docs/airbag.md).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "sim/airbag/wsu_bag.h"

namespace sim::solver {

struct WsuAirbagModel {
  std::string name;                                // channels airbag.<name>.*
  Eigen::Vector3d p_SA = Eigen::Vector3d::Zero();  // m, the bag's centre (X_A, Y_A, Z_A) in S
  airbag::WsuAirbagParams params;                  // axis a in S
  int torso = -1;                                  // ellipsoid whose centre is the torso c.g. X_T
  std::vector<int> ellipsoids;                     // the contact test's and the airbag plane's (TNE of them)
  double full_force_deflection = 0.0;              // m, δ_eff of (2.6-a)
};

// One evaluation: F_T, and how the airbag plane shares it among the ellipsoids (2.6).
struct WsuAirbagResult {
  double bag_force = 0.0;                 // N, F_T
  std::vector<double> deflection;         // m, δ of each ellipsoid into the airbag plane (≤ 0: none)
  std::vector<Eigen::Vector3d> f_W;       // N, on each ellipsoid
  std::vector<Eigen::Vector3d> p_W;       // m, where
  double force = 0.0;                     // N, Σ |f| on the occupant
};

}  // namespace sim::solver
