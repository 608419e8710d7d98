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

double shadow_area(const contact::Ellipsoid& e, const Eigen::Vector3d& n_W) {
  const Eigen::Vector3d m = e.R_WE.transpose() * n_W;
  const Eigen::Vector3d& s = e.semi_axes;
  return kPi * Eigen::Vector3d(s.y() * s.z() * m.x(), s.x() * s.z() * m.y(), s.x() * s.y() * m.z()).norm();
}

BagContact bag_contact(const BagShape& bag, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WO,
                       const contact::Ellipsoid& e) {
  const contact::Ellipsoid shape{bag.semi_axes, R_WB, p_WO};
  BagContact c;
  c.point = contact::contact_ellipsoid_ellipsoid(e, shape);
  if (!c.touching()) return c;
  const double h = shape.support_distance(c.point.n_W);  // the bag's extent toward the body
  const double delta = c.point.penetration;
  // The face grows with the bag's section until it is as large as the body's shadow, and stays so
  // (bag_geometry.h): δ* where the cap's base first reaches it, the volume taken past δ* a prism.
  const double shadow = shadow_area(e, c.point.n_W), widest = bag.cap_area(h, h);
  const double d_star = shadow < widest ? 1.0 - std::sqrt(1.0 - shadow / widest) : 2.0;
  if (delta <= d_star * h) {
    c.cap_volume = bag.cap_volume(delta, h);
    c.area = bag.cap_area(delta, h);
  } else {
    c.cap_volume = bag.cap_volume(d_star * h, h) + shadow * (delta - d_star * h);
    c.area = shadow;
  }
  return c;
}

}  // namespace sim::airbag
