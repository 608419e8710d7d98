// Tests sim/restraint/planar_wrap.cpp: the closed-form belt over one ellipsoid in a section plane,
// and solve_wrap_path's choice of that plane (through the obstacle's centre).
#include "sim/restraint/planar_wrap.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/core/units.h"

namespace sim::restraint {
namespace {

constexpr double kR = 0.1;  // m, sphere radius
constexpr double kW = 0.2;  // m, half the distance between the anchors

WrapObstacle front_wrapped_sphere(const Eigen::Vector3d& c) {
  WrapObstacle o;
  o.ellipsoid.semi_axes = {kR, kR, kR};
  o.ellipsoid.p_WE = c;
  o.wrap_side_E = Eigen::Vector3d::UnitX();  // the belt passes in front (+x)
  return o;
}

// Anchors at (x_a, ±W, 0) around a sphere at the origin, belt in front, plane z = 0: each half is
// the tangent √(d² − R²) plus the arc R(ψ − acos(R/d)) from the tangent point to the front
// (ψ the anchor's angle from +x), or the straight line when the tangent points have crossed.
double exact_length(double x_a) {
  const double d = std::hypot(x_a, kW), psi = std::atan2(kW, x_a);
  const double arc_half = psi - std::acos(kR / d);
  if (arc_half <= 0.0) return 2.0 * kW;
  return 2.0 * (std::sqrt(d * d - kR * kR) + kR * arc_half);
}

std::optional<PlanarWrap> wrap_at(double x_a) {
  return planar_wrap({x_a, kW, 0}, {x_a, -kW, 0}, front_wrapped_sphere({0, 0, 0}), Eigen::Vector3d::UnitZ(), 48);
}

TEST(PlanarWrap, MatchesTheTangentPlusArcLengthWhereverTheBodyIs) {
  // −0.05: the line cuts the body; −0.5: the body has moved far forward through the line (the
  // belt wraps more than half of it); +0.05, +0.3: the belt is in front of a body that moved back.
  for (double x_a : {-0.05, -0.5, 0.05, 0.3}) {
    const std::optional<PlanarWrap> w = wrap_at(x_a);
    ASSERT_TRUE(w.has_value()) << x_a;
    EXPECT_NEAR(w->length, exact_length(x_a), 1e-12) << x_a;
  }
  EXPECT_GT(wrap_at(-0.5)->length, 2.0 * kW + kR);  // wrapped, not the straight chord
  EXPECT_DOUBLE_EQ(wrap_at(0.3)->length, 2.0 * kW);
}

TEST(PlanarWrap, LengthIsContinuousAsTheBodyPassesThroughTheLine) {
  // dL/dx_a is at most 2 (each half's length changes at most as fast as its anchor moves): a jump
  // means the belt snapped across the body.
  const double dx = 1e-3;
  double prev = wrap_at(-0.6)->length;
  for (double x_a = -0.6 + dx; x_a <= 0.6; x_a += dx) {
    const double l = wrap_at(x_a)->length;
    ASSERT_LE(std::abs(l - prev), 2.0 * dx * (1.0 + 1e-9)) << "at x_a = " << x_a;
    prev = l;
  }
}

TEST(PlanarWrap, ArcNodesLieOnTheSurfaceOnTheGuideSide) {
  const std::optional<PlanarWrap> w = wrap_at(-0.5);
  ASSERT_TRUE(w.has_value());
  const auto& p = w->nodes_W;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    EXPECT_EQ(w->touching[i], 0);
    EXPECT_NEAR(p[i].norm(), kR, 1e-12);
  }
  // The arc passes the front point (x = R, y = 0).
  double best = 1.0;
  for (const auto& q : p) best = std::min(best, (q - Eigen::Vector3d(kR, 0, 0)).norm());
  EXPECT_LT(best, 2.0 * kPi * kR / 46.0);
}

TEST(PlanarWrap, EllipsoidAgreesWithTheProjectedRelaxation) {
  // A rotated ellipsoid that the line between the anchors cuts: the closed form and the iterative
  // taut string in the same section plane agree to the polyline's discretisation error. (Farther
  // forward, past a half wrap, the relaxation lets the nodes slip round the back and converges to
  // the chord; the closed form keeps the belt in front: the sphere cases above.)
  WrapObstacle o;
  o.ellipsoid.semi_axes = {0.11, 0.19, 0.14};
  o.ellipsoid.R_WE = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  o.ellipsoid.p_WE = {0.02, 0.01, -0.03};
  o.wrap_side_E = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a{0.0, 0.22, -0.05}, b{0.0, -0.22, -0.05};
  const WrapObstacle obstacles[] = {o};
  WrapPathOptions opt;
  opt.section_plane = true;
  WrapPathState closed;
  const double l_closed = solve_wrap_path(a, b, obstacles, opt, closed);
  EXPECT_EQ(closed.sweeps, 0);  // the closed form answered
  // Same plane, iterated: a second obstacle forces the relaxation; a 1 mm sphere 5 cm off the
  // plane next to the end anchor, which the path in the plane never touches.
  WrapObstacle aside = o;
  aside.ellipsoid.semi_axes = {1e-3, 1e-3, 1e-3};
  aside.ellipsoid.p_WE = b + Eigen::Vector3d(0, 0, 0.05);
  const WrapObstacle two[] = {o, aside};
  opt.nodes = 192;
  opt.tolerance = 1e-12;
  opt.max_sweeps = 200000;
  WrapPathState iterated;
  const double l_iter = solve_wrap_path(a, b, two, opt, iterated);
  ASSERT_TRUE(iterated.converged);
  // Chord deficit ≈ arc·(h/ρ)²/24 with h ≈ L/191, ρ ≥ 0.06 m: below 2e-5 m.
  EXPECT_GT(l_closed, l_iter);
  EXPECT_NEAR(l_closed, l_iter, 2e-5);
  EXPECT_GT(l_closed, (b - a).norm() + 0.05);  // wrapped round the front
}

}  // namespace
}  // namespace sim::restraint
