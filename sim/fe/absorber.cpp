#include "sim/fe/absorber.h"

#include <cmath>
#include <limits>
#include <vector>
#include <stdexcept>
#include <string>

namespace sim::fe {

AbsorberLaw fixed_load_absorber(double stroking_force, double stiffness) {
  AbsorberLaw law;
  law.stiffness = stiffness;
  law.crush_force = Table1D({0.0, 1.0}, {stroking_force, stroking_force}, Table1D::Outside::Hold);
  validate(law);
  return law;
}

void validate(const AbsorberLaw& law) {
  if (!(law.stiffness > 0.0) || !std::isfinite(law.stiffness))
    throw std::invalid_argument("absorber: stiffness must be positive, got " + std::to_string(law.stiffness));
  if (!(law.max_stroke > 0.0) || std::isnan(law.max_stroke))
    throw std::invalid_argument("absorber: max_stroke must be positive, got " + std::to_string(law.max_stroke));
  if (law.crush_force.empty()) throw std::invalid_argument("absorber: crush_force table is empty");
  if (law.crush_force.x_front() != 0.0) throw std::invalid_argument("absorber: crush_force must start at stroke 0");
  for (size_t i = 0; i < law.crush_force.size(); ++i) {
    if (!(law.crush_force.y()[i] > 0.0))
      throw std::invalid_argument("absorber: crush_force[" + std::to_string(i) + "] must be positive");
    if (i > 0) {
      const double slope = (law.crush_force.y()[i] - law.crush_force.y()[i - 1]) /
                           (law.crush_force.x()[i] - law.crush_force.x()[i - 1]);
      if (slope <= -law.stiffness)
        throw std::invalid_argument("absorber: crush_force segment " + std::to_string(i) +
                                    " softens faster than the elastic stiffness (no unique stroke)");
    }
  }
}

AbsorberResponse absorber_response(const AbsorberLaw& law, double deformation, double committed_stroke) {
  const double k = law.stiffness;
  AbsorberResponse r;
  r.stroke = committed_stroke;
  r.force = k * (deformation + committed_stroke);
  r.tangent = k;
  r.bottomed = committed_stroke >= law.max_stroke;
  if (r.force > 0.0) {
    if (law.slack_in_tension) r.force = r.tangent = 0.0;
    return r;
  }
  const double compression = -r.force;
  if (r.bottomed || compression <= law.crush_force(committed_stroke)) return r;
  // Return to the crush curve: compression − k·Δs = F_c(s + Δs), F_c piecewise linear. Walk the
  // segments from the committed stroke until the solution lies in the segment tried.
  const std::vector<double>& xs = law.crush_force.x();
  double s = committed_stroke;
  for (;;) {
    // Beyond the last point the table holds its end value (slope 0) or, Outside::Linear, continues
    // the end segment's slope; Table1D::slope gives either.
    const double h_eff = law.crush_force.slope(s);
    size_t seg = 0;
    while (seg + 1 < xs.size() && xs[seg + 1] <= s) ++seg;
    const double seg_end = seg + 1 < xs.size() ? xs[seg + 1] : std::numeric_limits<double>::infinity();
    const double ds = (-k * (deformation + s) - law.crush_force(s)) / (k + h_eff);
    if (s + ds > law.max_stroke && law.max_stroke <= seg_end) {
      // Bottoms within this segment: the stroke stops at s_max, the rest of the compression is
      // elastic (F = k·(δ + s_max), tangent k).
      r.stroke = law.max_stroke;
      r.force = k * (deformation + law.max_stroke);
      r.tangent = k;
      r.bottomed = true;
      return r;
    }
    if (s + ds <= seg_end || !std::isfinite(seg_end)) {
      r.stroke = s + ds;
      r.force = -law.crush_force(r.stroke);
      r.tangent = k * h_eff / (k + h_eff);
      return r;
    }
    s = seg_end;
  }
}

}  // namespace sim::fe
