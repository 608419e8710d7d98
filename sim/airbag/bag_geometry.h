#pragma once
// The shape of an unfolded bag and what an occupant ellipsoid pressing into it takes away.
//
// A spherical bag of full radius R (centre p_WO). An ellipsoid E that overlaps it by δ along the
// common normal n (contact::contact_ellipsoid_ellipsoid, n from the bag into E) flattens it: the
// bag loses the spherical cap of height δ that E occupies, and the flat face it leaves is the
// cap's base. ASSUMED (the sources model the contacted driver bag between parallel plates, HSRI
// §2.3; a plane cut is the same picture for one body): E is rigid against the fabric and the bag
// keeps its full radius elsewhere.
//   V_cap(δ) = π δ² (3R − δ)/3,   A(δ) = π (2Rδ − δ²) = dV_cap/dδ     (0 ≤ δ ≤ 2R)
// A(δ) = dV_cap/dδ makes the contact force (p − p_ambient)·A the derivative of the gas's work
// with respect to δ: the pressure force is conservative for a sealed bag, as it must be.
#include <Eigen/Core>

#include "sim/contact/contact_point.h"
#include "sim/contact/ellipsoid.h"

namespace sim::airbag {

struct SphereBag {
  double radius = 0.0;  // m, fully unfolded
  double volume() const;        // m³
  double surface_area() const;  // m²
  double cap_volume(double penetration) const;  // m³, δ clamped to [0, 2R]
  double cap_area(double penetration) const;    // m², the flat face's area
  // The radius of a sphere holding `volume` (for drawing a bag that is still unfolding).
  static double radius_of(double volume);
};

// One occupant ellipsoid against the bag.
struct BagContact {
  contact::ContactPoint point;  // n_W from the bag into the ellipsoid
  double cap_volume = 0.0;      // m³ taken from the bag
  double area = 0.0;            // m², the flat contact face
  bool touching() const { return point.touching(); }
};

// The bag (centre p_WO) against ellipsoid e.
BagContact bag_contact(const SphereBag& bag, const Eigen::Vector3d& p_WO, const contact::Ellipsoid& e);

}  // namespace sim::airbag
