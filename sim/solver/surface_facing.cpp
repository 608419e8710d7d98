#include "sim/solver/surface_facing.h"

#include <algorithm>
#include <limits>

#include "sim/core/number_text.h"
#include "sim/solver/state.h"

namespace sim::solver {

std::vector<ModelWarning> surfaces_facing_away(const Model& m, const State& s) {
  std::vector<ModelWarning> warnings;
  for (size_t i = 0; i < m.surfaces.size(); ++i) {
    const SurfaceModel& f = m.surfaces[i];
    if (!f.plane_F && !f.quad) continue;  // a mesh has no one normal
    int bodies = 0;
    double highest = -std::numeric_limits<double>::infinity();  // signed height of the nearest centre, m
    // Only centres over the face count: a body beside a finite face (below a seat back's top) says
    // nothing of which way it faces.
    for (const ContactModel& c : m.contacts) {
      const Eigen::Vector3d& p_WE = s.ellipsoid_W[c.ellipsoid].p_WE;
      if (c.surface != static_cast<int>(i) || !s.plane_W[i].covers(p_WE)) continue;
      ++bodies;
      highest = std::max(highest, s.plane_W[i].height(p_WE));
    }
    if (bodies == 0 || highest >= 0.0) continue;
    warnings.push_back({"surface.faces_away",
                        "surface '" + f.name + "' faces away from all " + std::to_string(bodies) + " bodies over it that it can touch at t = " +
                            number_text(s.mb.t, 4) + " s: every centre lies behind its plane (the nearest " +
                            number_text(-highest, 3) + " m), so it will push on none of them; its normal (P2 - P1) x (P3 - P2) "
                            "must point toward the occupant (give its corners in the other order)",
                        s.mb.t, "surface " + f.name, 1.0});
  }
  return warnings;
}

}  // namespace sim::solver
