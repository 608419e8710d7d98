#include "sim/airbag/bag_geometry.h"

#include <algorithm>
#include <cmath>

#include "sim/contact/ellipsoid_ellipsoid.h"
#include "sim/core/units.h"

namespace sim::airbag {

double BagShape::volume() const { return 4.0 / 3.0 * kPi * semi_axes.prod(); }

double BagShape::surface_area() const {
  const double a = semi_axes.x(), b = semi_axes.y(), c = semi_axes.z();
  if (a == b && b == c) return 4.0 * kPi * a * a;
  constexpr double p = 1.6075;
  const double ap = std::pow(a, p), bp = std::pow(b, p), cp = std::pow(c, p);
  return 4.0 * kPi * std::pow((ap * bp + ap * cp + bp * cp) / 3.0, 1.0 / p);
}

double BagShape::cap_volume(double penetration, double support) const {
  const double d = std::clamp(penetration / support, 0.0, 2.0);
  return semi_axes.prod() * kPi * d * d * (3.0 - d) / 3.0;
}

double BagShape::cap_area(double penetration, double support) const {
  const double d = std::clamp(penetration / support, 0.0, 2.0);
  return semi_axes.prod() / support * kPi * d * (2.0 - d);
}

BagContact bag_contact(const BagShape& bag, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WO,
                       const contact::Ellipsoid& e) {
  const contact::Ellipsoid shape{bag.semi_axes, R_WB, p_WO};
  BagContact c;
  c.point = contact::contact_ellipsoid_ellipsoid(e, shape);
  if (!c.touching()) return c;
  const double h = shape.support_distance(c.point.n_W);  // the bag's extent toward the body
  c.cap_volume = bag.cap_volume(c.point.penetration, h);
  c.area = bag.cap_area(c.point.penetration, h);
  return c;
}

}  // namespace sim::airbag
