#pragma once
// The shape of an unfolded bag and what an occupant ellipsoid pressing into it takes away.
//
// An ellipsoidal bag B of semi-axes (a, b, c) — a sphere when they are equal — with its axes
// R_WB and centre p_WO in W. An occupant ellipsoid E that overlaps it by δ along the common
// normal n (contact::contact_ellipsoid_ellipsoid, n from the bag into E) flattens it by a plane:
// the bag loses the cap of height δ that E occupies, and the flat face it leaves is the cap's base.
// ASSUMED (the sources model the contacted driver bag between parallel plates, HSRI §2.3; a plane
// cut is the same picture for one body): E is rigid against the fabric and the bag keeps its shape
// elsewhere.
//
// The bag is the unit ball under x = p_WO + R_WB D y, D = diag(a, b, c). A plane with unit normal n
// at depth δ below the bag's support plane h = h_B(n) maps to a plane at depth d = δ/h below the
// unit ball's, so (the affine map scales volumes by abc)
//   V_cap(δ) = abc · π d² (3 − d)/3,   A(δ) = dV_cap/dδ = (abc/h) · π (2d − d²)      (0 ≤ d ≤ 2);
// for a sphere of radius R: π δ²(3R − δ)/3 and π(2Rδ − δ²). A(δ) = dV_cap/dδ makes the contact
// force (p − p_ambient)·A the derivative of the gas's work with respect to δ: the pressure force
// is conservative for a sealed bag, as it must be. A is the area of the cap's base.
#include <Eigen/Core>

#include "sim/contact/contact_point.h"
#include "sim/contact/ellipsoid.h"

namespace sim::airbag {

struct BagShape {
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();  // m, fully unfolded (equal: a sphere)
  double volume() const;  // m³
  // m²: exact for a sphere; Thomsen's formula for an ellipsoid, 4π((aᵖbᵖ + aᵖcᵖ + bᵖcᵖ)/3)^(1/p),
  // p = 1.6075, within 1.1 % (the exact one is an elliptic integral; the area only scales the
  // fabric's leakage and heat loss).
  double surface_area() const;
  // m³ and m²: the cap cut at depth δ below the support plane of height h (d = δ/h clamped to [0, 2]).
  double cap_volume(double penetration, double support) const;
  double cap_area(double penetration, double support) const;
};

// One occupant ellipsoid against the bag.
struct BagContact {
  contact::ContactPoint point;  // n_W from the bag into the ellipsoid
  double cap_volume = 0.0;      // m³ taken from the bag
  double area = 0.0;            // m², the flat contact face
  bool touching() const { return point.touching(); }
};

// The area of e's shadow on a plane of normal n: π·|(bc·m_x, ac·m_y, ab·m_z)|, m = R_WEᵀ n.
double shadow_area(const contact::Ellipsoid& e, const Eigen::Vector3d& n_W);

// The bag (axes R_WB, centre p_WO) against ellipsoid e. The flat face is the cap's base only while
// that is smaller than e's shadow along n (a body as wide as the bag, a plate): a small body deep
// in a large bag (a head in a lap-belt bag) cannot be pushed on over more than its own shadow
// A_e. ASSUMED: past the depth δ* at which the base reaches A_e, the face stays A_e and the
// volume taken grows as the prism A_e·(δ − δ*), so that A = dV_cap/dδ still holds (the force stays
// conservative). δ* = h·(1 − sqrt(1 − A_e/A_max)), A_max = π·abc/h the widest section.
BagContact bag_contact(const BagShape& bag, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WO,
                       const contact::Ellipsoid& e);

}  // namespace sim::airbag
