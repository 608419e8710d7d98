#include "sim/airbag/bag_geometry.h"

#include <algorithm>
#include <cmath>

#include "sim/contact/ellipsoid_ellipsoid.h"
#include "sim/core/units.h"

namespace sim::airbag {

double SphereBag::volume() const { return 4.0 / 3.0 * kPi * radius * radius * radius; }
double SphereBag::surface_area() const { return 4.0 * kPi * radius * radius; }

double SphereBag::cap_volume(double penetration) const {
  const double d = std::clamp(penetration, 0.0, 2.0 * radius);
  return kPi * d * d * (3.0 * radius - d) / 3.0;
}

double SphereBag::cap_area(double penetration) const {
  const double d = std::clamp(penetration, 0.0, 2.0 * radius);
  return kPi * d * (2.0 * radius - d);
}

double SphereBag::radius_of(double volume) { return std::cbrt(std::max(0.0, volume) * 3.0 / (4.0 * kPi)); }

BagContact bag_contact(const SphereBag& bag, const Eigen::Vector3d& p_WO, const contact::Ellipsoid& e) {
  const contact::Ellipsoid sphere{Eigen::Vector3d::Constant(bag.radius), Eigen::Matrix3d::Identity(), p_WO};
  BagContact c;
  c.point = contact::contact_ellipsoid_ellipsoid(e, sphere);
  if (!c.touching()) return c;
  c.cap_volume = bag.cap_volume(c.point.penetration);
  c.area = bag.cap_area(c.point.penetration);
  return c;
}

}  // namespace sim::airbag
