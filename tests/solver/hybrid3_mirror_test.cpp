// Mirror symmetry of the Hybrid III 50th data as the solver reads it (data/occupants/
// hybrid3-50th.yaml through sim::load_deck): left and right segments, joint frames, cardan
// characteristics, ellipsoids and posture mirror each other about the x-z plane, and the centre
// segments are symmetric in themselves. The one asymmetry is the head's printed inertia axes.
#include <gtest/gtest.h>

#include <cmath>

#include "solver_test_util.h"

namespace {

using namespace solver_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

const Matrix3d kMirror = Vector3d(1, -1, 1).asDiagonal();  // y -> -y

std::string partner(std::string n) {
  if (auto i = n.find("left"); i != std::string::npos) return n.replace(i, 4, "right");
  if (auto i = n.find("right"); i != std::string::npos) return n.replace(i, 5, "left");
  return n;
}

// D = R_Lᵀ M R_R for two frames that should mirror each other: a diagonal ±1 reflection when the
// right frame is the mirror image of the left one up to flipped axes (then rotation k of a joint
// angle maps to −D_kk times it). Returns false when D is not diagonal.
bool mirror_axes(const Matrix3d& R_L, const Matrix3d& R_R, Vector3d& d) {
  const Matrix3d D = R_L.transpose() * kMirror * R_R;
  const Vector3d diag = D.diagonal();
  d = diag.array().sign();
  return (D - Matrix3d(d.asDiagonal())).cwiseAbs().maxCoeff() < 1e-12;
}

// f_R(x) = s f_L(s x) on a grid covering both tables (s = ±1): the mirror image of a characteristic.
bool mirrored_table(const sim::Table1D& L, const sim::Table1D& R, double s) {
  const double lo = std::min(L.x_front(), -L.x_back()) - 1.0, hi = std::max(L.x_back(), -L.x_front()) + 1.0;
  double scale = 1.0;
  for (double y : L.y()) scale = std::max(scale, std::abs(y));
  for (int i = 0; i <= 400; ++i) {
    const double x = lo + (hi - lo) * i / 400.0;
    if (std::abs(R(x) - s * L(s * x)) > 1e-9 * scale) return false;
  }
  return true;
}

TEST(Hybrid3Mirror, DataIsSymmetricButTheHeadInertiaAxes) {
  const fs::path dir = fresh_dir("hybrid3_mirror");
  const sim::DeckSpec deck = sim::load_deck(write_text(dir / "d.yaml", R"(title: mirror
occupants: [{name: occ, model: hybrid3-50th, position: {pelvis: [0, 0, 0.5]}, seating: {method: none}}]
pulse: {initial_velocity: [0, 0, 0]}
solver: {t_end: 0.001}
output: {print_interval: 0.001, frames: false, animation: false, report: false}
criteria: {regulation: none}
)"));
  const sim::OccupantModelSpec& om = deck.occupants.at(0).model;
  std::vector<std::string> asymmetric;
  int pairs = 0;
  for (const sim::SegmentSpec& L : om.segments) {
    const int r = om.find_segment(partner(L.name));
    ASSERT_GE(r, 0) << L.name;
    const sim::SegmentSpec& R = om.segments[static_cast<size_t>(r)];
    if (L.name.find("right") != std::string::npos) continue;  // each pair once, from the left
    if (&L != &R) ++pairs;
    const auto check = [&](bool ok, const std::string& what) {
      if (!ok) asymmetric.push_back(L.name + " " + what);
    };
    check(L.mass == R.mass, "mass");
    check((kMirror * L.p_BBcm - R.p_BBcm).norm() < 1e-12, "mass centre");
    const Matrix3d I_L = L.inertia_B(), I_R = R.inertia_B();
    check((kMirror * I_L * kMirror - I_R).cwiseAbs().maxCoeff() < 1e-12 * I_L.norm(), "inertia");
    for (size_t e = 0; e < L.ellipsoids.size(); ++e) {
      const sim::EllipsoidSpec &a = L.ellipsoids[e], &b = R.ellipsoids.at(e);
      Vector3d d;
      check(partner(a.name) == b.name && (kMirror * a.p_BE - b.p_BE).norm() < 1e-12 && a.semi_axes == b.semi_axes &&
                mirror_axes(a.R_BE, b.R_BE, d) && a.degree == b.degree,
            "ellipsoid " + a.name);
    }
    if (!L.joint) continue;
    const sim::JointSpec &jL = *L.joint, &jR = *R.joint;
    Vector3d d, d_child;
    check(jL.type == jR.type && (kMirror * jL.p_PJ - jR.p_PJ).norm() < 1e-12 && (kMirror * jL.p_BJ - jR.p_BJ).norm() < 1e-12,
          "joint centre");
    const bool frames = mirror_axes(jL.R_PJp, jR.R_PJp, d) && mirror_axes(jL.R_BJc, jR.R_BJc, d_child) && d == d_child;
    check(frames, "joint frames");
    if (!frames) continue;
    const sim::ResistanceSpec &rL = jL.resistance, &rR = jR.resistance;
    check(rL.model == rR.model && rL.damping == rR.damping && rL.friction == rR.friction, "resistance");
    for (size_t k = 0; k < rL.dofs.size(); ++k) {  // cardan angle k turns about axis k: mirrored by −d_k
      const sim::DofResistanceSpec &a = rL.dofs[k], &b = rR.dofs.at(k);
      check(a.dof == b.dof && a.damping == b.damping && a.friction == b.friction &&
                mirrored_table(a.loading, b.loading, -d[a.dof]),
            "cardan dof " + std::to_string(a.dof));
    }
    if (rL.torsion) {  // flexion-torsion: flexion is mirror-invariant, torsion about z turns sign (−d_z)
      check(mirrored_table(*rL.torsion, *rR.torsion, -d.z()) && mirrored_table(*rL.flexion, *rR.flexion, 1.0), "torsion");
    }
  }
  EXPECT_EQ(pairs, 5);  // arms (upper, lower) and legs (upper, lower, foot)
  // The head's cosine matrix as printed (0.0002, -0.0001, 0.0006, -0.0006 couple y to x and z)
  // gives it products of inertia Ixy, Iyz ~1e-6 kg·m²: not a transcription error (the paper prints
  // 4 decimals) but rounding in the source, so the file keeps it and the symmetry test of the
  // dynamics uses a symmetrised copy (symmetry_test.cpp).
  ASSERT_EQ(asymmetric, std::vector<std::string>{"head inertia"});
  const sim::SegmentSpec& head = om.segments[static_cast<size_t>(om.find_segment("head"))];
  const Matrix3d I = head.inertia_B();
  std::cout << "head inertia products Ixy " << I(0, 1) << ", Iyz " << I(1, 2) << " kg*m^2\n";
  EXPECT_GT(std::abs(I(1, 2)), 1e-7);
  EXPECT_LT(std::max(std::abs(I(0, 1)), std::abs(I(1, 2))), 1e-5);  // 4e-4 of the moments: rounding-sized
  // The posture mirrors too (rotations about y are their own mirror image).
  ASSERT_TRUE(om.initial_posture);
  for (const auto& [name, R_SB] : om.initial_posture->segments)
    EXPECT_LT((kMirror * R_SB * kMirror - om.initial_posture->segments.at(partner(name))).norm(), 1e-12) << name;
}

}  // namespace
