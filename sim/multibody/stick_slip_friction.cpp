#include "sim/multibody/stick_slip_friction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sim::mb {

void StickSlipFriction::validate(const char* who) const {
  if (!(limit >= 0.0) || !std::isfinite(limit)) throw std::invalid_argument(std::string(who) + ": hold torque must be >= 0");
  if (!(stick_angle > 0.0) || !std::isfinite(stick_angle))
    throw std::invalid_argument(std::string(who) + ": stick_angle must be > 0");
  if (!(stick_time >= 0.0) || !std::isfinite(stick_time)) throw std::invalid_argument(std::string(who) + ": stick_time must be >= 0");
}

double StickSlipFriction::torque(double deflection, double rate) const {
  const double k = stiffness();
  return -std::clamp(k * (deflection + stick_time * rate), -limit, limit);
}

double StickSlipFriction::committed_deflection(double deflection) const {
  return std::clamp(deflection, -stick_angle, stick_angle);
}

Vec3 StickSlipFriction::torque(const Vec3& deflection, const Vec3& rate) const {
  const Vec3 t = stiffness() * (deflection + stick_time * rate);
  const double n = t.norm();
  return n > limit ? Vec3(-limit / n * t) : Vec3(-t);
}

Vec3 StickSlipFriction::committed_deflection(const Vec3& deflection) const {
  const double n = deflection.norm();
  return n > stick_angle ? Vec3(stick_angle / n * deflection) : deflection;
}

}  // namespace sim::mb
