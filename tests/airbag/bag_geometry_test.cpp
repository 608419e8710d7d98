// The bag's cap against the closed forms of sphere and ellipsoid caps and the ellipsoid pair routine.
#include "sim/airbag/bag_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/units.h"

namespace sim::airbag {
namespace {

TEST(BagShape, SphereCapIsTheSphericalCapAndItsAreaTheDerivative) {
  const BagShape bag{Eigen::Vector3d::Constant(0.3)};
  for (double d : {0.01, 0.1, 0.3, 0.45}) {
    EXPECT_NEAR(bag.cap_volume(d, 0.3), kPi * d * d * (0.9 - d) / 3.0, 1e-15) << d;
    EXPECT_NEAR(bag.cap_area(d, 0.3), kPi * (0.6 * d - d * d), 1e-15) << d;
    const double h = 1e-6;
    EXPECT_NEAR((bag.cap_volume(d + h, 0.3) - bag.cap_volume(d - h, 0.3)) / (2 * h) / bag.cap_area(d, 0.3), 1.0, 1e-8) << d;
  }
  EXPECT_NEAR(bag.cap_volume(0.6, 0.3), bag.volume(), 1e-15);
  EXPECT_EQ(bag.cap_volume(-0.1, 0.3), 0.0);
  EXPECT_NEAR(bag.surface_area(), 4.0 * kPi * 0.09, 1e-15);
}

TEST(BagShape, EllipsoidCapAlongAnAxisIsTheClosedForm) {
  // Cut normal to x at depth δ: V = π b c δ² (3a − δ) / (3a²), face π b c (2δ/a − δ²/a²).
  const double a = 0.4, b = 0.25, c = 0.2;
  const BagShape bag{{a, b, c}};
  for (double d : {0.02, 0.2, 0.5}) {
    EXPECT_NEAR(bag.cap_volume(d, a), kPi * b * c * d * d * (3 * a - d) / (3 * a * a), 1e-15) << d;
    EXPECT_NEAR(bag.cap_area(d, a), kPi * b * c * (2 * d / a - d * d / (a * a)), 1e-15) << d;
  }
  // Thomsen's area against the exact area of a prolate spheroid (a > b = c).
  const BagShape prolate{{0.4, 0.2, 0.2}};
  const double e = std::sqrt(1.0 - 0.04 / 0.16);
  const double exact = 2.0 * kPi * 0.04 * (1.0 + 0.4 / (0.2 * e) * std::asin(e));
  EXPECT_NEAR(prolate.surface_area() / exact, 1.0, 0.011);
}

TEST(BagShape, ContactWithASphericalBodyPenetratesByTheOverlap) {
  const BagShape bag{Eigen::Vector3d::Constant(0.3)};
  const contact::Ellipsoid head{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(), {0.35, 0, 0}};
  const BagContact c = bag_contact(bag, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), head);
  ASSERT_TRUE(c.touching());
  EXPECT_NEAR(c.point.penetration, 0.05, 1e-12);
  EXPECT_NEAR(c.point.n_W.x(), 1.0, 1e-12);  // from the bag into the body
  // The cap's base π·0.05·0.55 = 0.086 m² is wider than the ball's shadow: the face is the shadow.
  EXPECT_NEAR(c.area, kPi * 0.01, 1e-12);
  const contact::Ellipsoid apart{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(), {0.45, 0, 0}};
  EXPECT_FALSE(bag_contact(bag, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), apart).touching());
  // An ellipsoid bag turned by 90° about z: its 0.4 m axis along y; a ball on the y axis.
  const BagShape long_bag{{0.4, 0.25, 0.2}};
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const contact::Ellipsoid side{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(), {0, 0.45, 0}};
  const BagContact s = bag_contact(long_bag, R, Eigen::Vector3d::Zero(), side);
  ASSERT_TRUE(s.touching());
  EXPECT_NEAR(s.point.penetration, 0.05, 1e-9);
  // Its section along y reaches the ball's shadow π·0.01 at δ* = 0.4·(1 − sqrt(1 − 0.01/0.05)):
  // the closed-form cap up to δ*, the shadow's prism after.
  const double d_star = 0.4 * (1.0 - std::sqrt(0.8)), u = d_star / 0.4;
  EXPECT_NEAR(s.cap_volume, kPi * 0.4 * 0.25 * 0.2 * u * u * (3.0 - u) / 3.0 + kPi * 0.01 * (0.05 - d_star), 1e-9);
}

}  // namespace
}  // namespace sim::airbag

// A ball of radius 0.1 m deep in a bag of radius 0.3 m: the face is the cap's base until that is
// the ball's shadow π·0.1² (δ* = 0.3·(1 − sqrt(1 − 0.01/0.09)) = 0.01716 m), then stays it; the
// volume taken has that face as its derivative on both sides of δ* (central differences).
TEST(BagShape, FaceIsBoundedByTheBodysShadow) {
  sim::airbag::BagShape bag;
  bag.semi_axes = Eigen::Vector3d::Constant(0.3);
  auto at = [&](double delta) {
    const sim::contact::Ellipsoid ball{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(),
                                       Eigen::Vector3d(0.4 - delta, 0, 0)};
    return sim::airbag::bag_contact(bag, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), ball);
  };
  const double shadow = sim::kPi * 0.01, d_star = 0.3 * (1.0 - std::sqrt(1.0 - 0.01 / 0.09));
  EXPECT_NEAR(at(0.01).area, sim::kPi * (2 * 0.3 * 0.01 - 0.01 * 0.01), 1e-9);  // before δ*: the cap
  EXPECT_NEAR(at(d_star + 1e-4).area, shadow, 1e-9);
  EXPECT_NEAR(at(0.15).area, shadow, 1e-9);
  EXPECT_NEAR(at(0.15).cap_volume, sim::kPi * d_star * d_star * (0.9 - d_star) / 3.0 + shadow * (0.15 - d_star), 1e-9);
  for (const double delta : {0.01, d_star - 1e-3, d_star + 1e-3, 0.08, 0.15}) {
    const double h = 1e-6;
    EXPECT_NEAR((at(delta + h).cap_volume - at(delta - h).cap_volume) / (2 * h), at(delta).area, 1e-7) << delta;
  }
}
