#include "sim/contact/ellipsoid_plane.h"

namespace sim::contact {

ContactPoint contact_ellipsoid_plane(const Ellipsoid& a, const FinitePlane& b) {
  ContactPoint c;
  c.n_W = b.n_W;
  const double h = a.support_distance(b.n_W);
  const double d = b.height(a.p_WE);
  c.penetration = h - d;
  c.p_WA = a.p_WE - a.support_offset(b.n_W);
  c.p_WB = c.p_WA + c.penetration * b.n_W;
  c.in_range = b.covers(c.p_WA) && d > 0.0;
  return c;
}

}  // namespace sim::contact
