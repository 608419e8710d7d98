#include "sim/fe/rupture.h"

#include <cmath>

namespace sim::fe {

const char* to_string(RuptureCause cause) {
  switch (cause) {
    case RuptureCause::Strain: return "strain";
    case RuptureCause::Stress: return "stress";
    case RuptureCause::Fitting: return "fitting";
  }
  return "?";
}

void keep_worst(std::optional<Rupture>& worst, const Rupture& candidate) {
  if (candidate.value < candidate.limit) return;
  if (!worst || candidate.value / candidate.limit > worst->value / worst->limit) worst = candidate;
}

std::optional<Rupture> check_rupture(const RuptureLaw& law, const Section& section, const Material& material,
                                     const BeamTrial& trial,
                                     const std::array<Eigen::Vector3d, 2>& end_force_W) {
  std::optional<Rupture> worst;
  for (int end = 0; end < 2; ++end) {
    const std::vector<double>& stress = trial.stress[end];
    for (size_t k = 0; k < stress.size() && k < section.points.size(); ++k) {
      const SectionPoint& p = section.points[k];
      // σ = E·(ε − εp) (material.h) solved for the total strain.
      const double strain = stress[k] / material.E + trial.fibre[end][k].plastic_strain;
      if (law.strain) keep_worst(worst, {0, end, RuptureCause::Strain, std::abs(strain), *law.strain, 0.0, end_force_W[end], p.y, p.z});
      if (law.stress) keep_worst(worst, {0, end, RuptureCause::Stress, std::abs(stress[k]), *law.stress, 0.0, end_force_W[end], p.y, p.z});
    }
    if (const std::optional<FittingLaw>& f = law.fitting[end])
      keep_worst(worst, {0, end, RuptureCause::Fitting, f->fitting_factor * end_force_W[end].norm(), f->allowable_load, 0.0,
                         end_force_W[end]});
  }
  return worst;
}

}  // namespace sim::fe
