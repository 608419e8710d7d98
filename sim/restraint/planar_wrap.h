#pragma once
// The taut belt over one ellipsoid in a section plane, in closed form (SOM-TA 2.4.2: "the arc
// length from that point, over the surface, to the buckle", planar sections):
//
//   start ── straight ── T1 ⌒ arc over the section ellipse ⌒ T2 ── straight ── end
//
// The plane cuts the ellipsoid in an ellipse; the affine map y = diag(a)⁻¹ R_WEᵀ (x − p_WE) turns
// the ellipsoid into the unit sphere and the ellipse into a circle, and keeps lines, tangency and
// incidence, so the tangent points T1, T2 from the two ends are found on the circle (at
// ±acos(r/d) from each end's direction) and mapped back. The arc runs on the guide side (the obstacle's wrap_side_E): a body that
// has moved through the line between the ends is still wrapped (the belt cannot pass through it),
// a body that has moved away from the belt leaves it straight (slack); its length
// is integrated by 16-point Gauss-Legendre on the ellipse (exact to round-off for the smooth
// integrand at seat-belt eccentricities).
//
// Used by solve_wrap_path when the path is held in a section plane over a single obstacle: it
// gives the same path the projected relaxation converges to, without iterating.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/restraint/wrap_path.h"

namespace sim::restraint {

struct PlanarWrap {
  std::vector<Eigen::Vector3d> nodes_W;  // start, then n−2 points from T1 to T2 on the arc, then end
  std::vector<int> touching;             // 0 on the arc, −1 at the ends (and everywhere when clear)
  double length = 0.0;                   // m: the two straight parts plus the exact arc
  std::optional<Eigen::Vector3d> arc_mid_W;  // the arc's midpoint in θ; none for the straight line
};

// nullopt when the closed form does not apply (an end inside the ellipsoid's section, or the
// plane missing the ellipsoid while the straight line cuts it): the caller then iterates.
std::optional<PlanarWrap> planar_wrap(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                                      const WrapObstacle& obstacle, const Eigen::Vector3d& plane_n_W, int nodes);

// The same into `out`, reusing its vectors' storage (a belt solves its path at every evaluation);
// false, with `out` untouched, where the other returns nullopt.
bool planar_wrap(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W, const WrapObstacle& obstacle,
                 const Eigen::Vector3d& plane_n_W, int nodes, PlanarWrap& out);

}  // namespace sim::restraint
