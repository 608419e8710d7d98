#include "sim/multibody/joint_arc_beam.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/multibody/rotation.h"

namespace sim::mb {
namespace {

// Below this |φ| the closed forms lose digits to cancellation (1 − cos φ and φ − sin φ over φ³ in
// the derivatives: ~1e-16/φ³ absolute, 2e-7 at φ = 1e-3); at 0.05 that is ~2e-12, and the series
// below, truncated after the φ⁹ terms, are exact there to round-off (next terms < 1e-20).
constexpr double kSeriesBelow = 0.05;

struct ArcFunctions {
  double h1, h2;    // (1 − cos φ)/φ², (φ − sin φ)/φ²
  double dh1, dh2;  // their derivatives
};

ArcFunctions arc_functions(double phi) {
  const double p2 = phi * phi;
  if (std::abs(phi) < kSeriesBelow) {
    // h1 = Σ (−1)^k φ^{2k}/(2k+2)!, h2 = Σ (−1)^k φ^{2k+1}/(2k+3)!
    const double p4 = p2 * p2, p6 = p4 * p2, p8 = p4 * p4;
    return {0.5 - p2 / 24.0 + p4 / 720.0 - p6 / 40320.0 + p8 / 3628800.0,
            phi * (1.0 / 6.0 - p2 / 120.0 + p4 / 5040.0 - p6 / 362880.0 + p8 / 39916800.0),
            phi * (-1.0 / 12.0 + p2 / 180.0 - 6.0 * p4 / 40320.0 + 8.0 * p6 / 3628800.0),
            1.0 / 6.0 - 3.0 * p2 / 120.0 + 5.0 * p4 / 5040.0 - 7.0 * p6 / 362880.0 + 9.0 * p8 / 39916800.0};
  }
  const double c = std::cos(phi), s = std::sin(phi), p3 = p2 * phi;
  const double h1 = (1.0 - c) / p2, h2 = (phi - s) / p2;
  return {h1, h2, s / p2 - 2.0 * (1.0 - c) / p3, (1.0 - c) / p2 - 2.0 * (phi - s) / p3};
}

}  // namespace

JointArcBeam::JointArcBeam(double unloaded_length) : rest_length(unloaded_length) {
  if (!(rest_length > 0.0) || !std::isfinite(rest_length))
    throw std::invalid_argument("JointArcBeam: rest_length must be > 0, got " + std::to_string(rest_length));
}

Vec3 arc_end_offset(double phi, double s) {
  const ArcFunctions a = arc_functions(phi);
  return s * Vec3(phi * a.h1, 0.0, 1.0 - phi * a.h2);  // f = φ h1, g = 1 − φ h2
}

// (q, v) -> X_J, S, vJ, cJ (see the header).
void JointArcBeam::calc(const double* q, const double* v, JointKinematics& k) const {
  const double phi = q[0], s = rest_length + q[1];
  const ArcFunctions a = arc_functions(phi);
  k.X_J = Transform(rot_y(phi), s * Vec3(phi * a.h1, 0.0, 1.0 - phi * a.h2));
  k.S.setZero(6, 2);
  k.S.col(0) << Vec3::UnitY(), s * Vec3(a.h1, 0.0, a.h2);
  k.S.col(1) << Vec3::Zero(), Vec3(-phi * a.h1, 0.0, 1.0 - phi * a.h2);
  k.vJ = Motion(Vec6(k.S * Eigen::Vector2d(v[0], v[1])));
  k.cJ = Motion(Vec3::Zero(), v[0] * (s * v[0] - phi * v[1]) * Vec3(a.dh1, 0.0, a.dh2));
}

}  // namespace sim::mb
