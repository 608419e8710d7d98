// The sphere bag's cap against its closed forms and the ellipsoid pair routine.
#include "sim/airbag/bag_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/units.h"

namespace sim::airbag {
namespace {

TEST(SphereBag, CapAreaIsTheDerivativeOfTheCapVolume) {
  const SphereBag bag{0.3};
  for (double d : {0.01, 0.1, 0.3, 0.45}) {
    const double h = 1e-6;
    const double dV = (bag.cap_volume(d + h) - bag.cap_volume(d - h)) / (2 * h);
    EXPECT_NEAR(dV / bag.cap_area(d), 1.0, 1e-8) << d;
  }
  EXPECT_NEAR(bag.cap_volume(0.6), bag.volume(), 1e-15);
  EXPECT_NEAR(bag.cap_volume(0.3), 0.5 * bag.volume(), 1e-15);
  EXPECT_EQ(bag.cap_volume(-0.1), 0.0);
  EXPECT_NEAR(SphereBag::radius_of(bag.volume()), 0.3, 1e-15);
}

TEST(SphereBag, ContactWithASphericalBodyPenetratesByTheOverlapOfTheRadii) {
  const SphereBag bag{0.3};
  const contact::Ellipsoid head{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(), {0.35, 0, 0}};
  const BagContact c = bag_contact(bag, Eigen::Vector3d::Zero(), head);
  ASSERT_TRUE(c.touching());
  EXPECT_NEAR(c.point.penetration, 0.05, 1e-12);
  EXPECT_NEAR(c.point.n_W.x(), 1.0, 1e-12);  // from the bag into the body
  EXPECT_NEAR(c.area, kPi * 0.05 * (0.6 - 0.05), 1e-12);
  const contact::Ellipsoid apart{Eigen::Vector3d::Constant(0.1), Eigen::Matrix3d::Identity(), {0.45, 0, 0}};
  EXPECT_FALSE(bag_contact(bag, Eigen::Vector3d::Zero(), apart).touching());
}

}  // namespace
}  // namespace sim::airbag
