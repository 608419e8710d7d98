#include "sim/spec/deck_spec.h"

namespace sim {

Eigen::Matrix3d SegmentSpec::inertia_B() const {
  Eigen::Matrix3d I_I = inertia.asDiagonal();
  I_I(0, 1) = I_I(1, 0) = -inertia_products.x();
  I_I(0, 2) = I_I(2, 0) = -inertia_products.y();
  I_I(1, 2) = I_I(2, 1) = -inertia_products.z();
  return R_BI * I_I * R_BI.transpose();
}

double OccupantModelSpec::total_mass() const {
  double m = 0.0;
  for (const SegmentSpec& s : segments) m += s.mass;
  return m;
}

int OccupantModelSpec::find_segment(const std::string& segment_name) const {
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == segment_name) return static_cast<int>(i);
  return -1;
}

SourceLocation DeckSpec::place_of(const std::string& key_path) const {
  const auto it = places.find(key_path);
  return it != places.end() ? it->second : SourceLocation{path.string(), 0, 0};
}

}  // namespace sim
