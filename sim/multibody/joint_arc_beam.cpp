#include "sim/multibody/joint_arc_beam.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/multibody/rotation.h"

namespace sim::mb {
namespace {

// Below this |φ| the closed forms lose digits to cancellation (1 − cos φ, φ − sin φ); the series
// truncated after φ⁶ is then exact to round-off (next term ~φ⁸/10⁶ < 1e-30).
constexpr double kSeriesBelow = 1e-3;

struct ArcFunctions {
  double h1, h2;    // (1 − cos φ)/φ², (φ − sin φ)/φ²
  double dh1, dh2;  // their derivatives
};

ArcFunctions arc_functions(double phi) {
  const double p2 = phi * phi;
  if (std::abs(phi) < kSeriesBelow) {
    return {0.5 - p2 / 24.0 + p2 * p2 / 720.0, phi / 6.0 - phi * p2 / 120.0 + phi * p2 * p2 / 5040.0,
            -phi / 12.0 + phi * p2 / 180.0, 1.0 / 6.0 - p2 / 40.0 + p2 * p2 / 1008.0};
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
