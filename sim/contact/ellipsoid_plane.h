#pragma once
// Ellipsoid A against finite plane B: exact penetration in closed form.
//
//   n_E = R_WEᵀ n,  h = |D n_E|            support distance of A along −n
//   d   = (p_WE − P2)·n                    height of the centre above the plane
//   δ   = h − d                            penetration (< 0: the gap, exact)
//   p_WA = p_WE − σ(n)                     deepest point of A (support point along −n)
//   p_WB = p_WA + δ n                      its projection onto the plane
//
// in_range is false when p_WA does not project inside the (tolerance-grown) parallelogram, or
// when the centre is behind the plane (d ≤ 0): such a body has gone round an edge of the finite
// plane, and pushing it back out through the face (δ > h) would be an explosion, not a contact.
// n_W of the result is the plane normal (force on A along +n).
#include "sim/contact/contact_point.h"
#include "sim/contact/ellipsoid.h"
#include "sim/contact/finite_plane.h"

namespace sim::contact {

// (A, B) → ContactPoint. No allocation; about 60 flops.
ContactPoint contact_ellipsoid_plane(const Ellipsoid& a, const FinitePlane& b);

}  // namespace sim::contact
