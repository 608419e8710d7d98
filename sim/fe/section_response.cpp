#include "sim/fe/section_response.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim::fe {

SectionResponse integrate_section(const Section& section, const Material& material, const Eigen::Vector3d& e,
                                  const std::vector<FibreState>& committed, const std::vector<double>& radial_scale,
                                  std::vector<FibreState>& trial, std::vector<double>& stress) {
  const size_t n = section.points.size();
  trial.resize(n);
  stress.resize(n);
  SectionResponse r;
  if (material.elastic()) {  // σ = E·ε everywhere: no fibre update, the point states stay as they are
    double a = 0.0, ay = 0.0, az = 0.0, ayy = 0.0, ayz = 0.0, azz = 0.0;  // Σ w·(1, y, z, y², yz, z²)
    for (size_t k = 0; k < n; ++k) {
      const SectionPoint& p = section.points[k];
      const double y = -radial_scale[k] * p.y, z = radial_scale[k] * p.z;  // b = (1, y, z)
      stress[k] = material.E * (e[0] + y * e[1] + z * e[2]);
      trial[k] = committed[k];
      a += p.area, ay += p.area * y, az += p.area * z;
      ayy += p.area * y * y, ayz += p.area * y * z, azz += p.area * z * z;
    }
    r.S << a, ay, az, ay, ayy, ayz, az, ayz, azz;
    r.S *= material.E;
    r.s = r.S * e;
    return r;
  }
  for (size_t k = 0; k < n; ++k) {
    const SectionPoint& p = section.points[k];
    const Eigen::Vector3d b(1.0, -radial_scale[k] * p.y, radial_scale[k] * p.z);
    const FibreStress fs = fibre_update(material, committed[k], b.dot(e), trial[k]);
    stress[k] = fs.stress;
    if (p.area == 0.0) continue;  // stress-only extreme fibre
    r.s += (fs.stress * p.area) * b;
    r.S += (fs.tangent * p.area) * b * b.transpose();
  }
  return r;
}

double local_buckling_stress(const Section& section, const Material& material) {
  if (section.buckling_diameter <= 0.0) return std::numeric_limits<double>::infinity();
  return std::min(0.4 * material.E * section.wall_thickness / section.buckling_diameter, material.yield1);
}

bool apply_local_buckling(const Section& section, const Material& material, double buckling_exponent,
                          const std::vector<double>& stress, std::vector<double>& radial_scale) {
  const double sigma_l = local_buckling_stress(section, material);
  if (!std::isfinite(sigma_l)) return false;
  bool moved = false;
  for (size_t k = 0; k < stress.size(); ++k) {
    if (stress[k] < -sigma_l) {  // compressive beyond σ_L
      radial_scale[k] *= std::pow(sigma_l / -stress[k], buckling_exponent);
      moved = true;
    }
  }
  return moved;
}

}  // namespace sim::fe
