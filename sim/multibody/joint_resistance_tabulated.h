#pragma once
// MADYMO tabulated joint characteristic for one degree of freedom x (a cardan angle, a flexion
// or torsion angle) (madymo-hybrid3 digest §4.1-4.3):
//
//   τ = −[ T(x) + c·ẋ + F(x − a, ẋ) ]                     generalized torque on x [N·m]
//
// T is the elastic-hysteretic torque. Loading follows the table f(x) (LO). Without hysteresis
// (hysteresis_slope = 0 and no unloading table) T = f(x). With hysteresis T moves along a line of
// slope k_h (the hysteresis slope) from its last value and is clamped into the band between the
// loading curve and the unloading curve u(x) (UNL; default u ≡ 0):
//     T_trial = T_c + k_h·(x − x_c)
//     T = clamp(T_trial, min(f(x), u(x)), max(f(x), u(x)))
// (a stop operator, energetically passive: a closed path in x never returns work). With an
// unloading table and k_h = 0, T drops straight onto u(x) when x reverses. (x_c, T_c) are the
// committed history, updated by commit() after each accepted step only, so Runge-Kutta stages and
// rejected steps never change it. c: damping [N·m·s/rad]; F: Coulomb friction [N·m] as a stick
// spring with a sliding anchor a, also committed history (stick_slip_friction.h: it holds below
// F and slides at F, where tanh(ẋ/ε) crept and was a stiff damper F/ε near rest).
#include <optional>

#include "sim/core/table.h"
#include "sim/multibody/stick_slip_friction.h"

namespace sim::mb {

struct TabulatedDofParams {
  Table1D loading;                  // f: x [rad] -> T [N·m], required
  std::optional<Table1D> unloading; // u: x [rad] -> T [N·m]; empty: u ≡ 0 (with hysteresis)
  double hysteresis_slope = 0.0;    // k_h [N·m/rad] ≥ 0 (0 with no unloading table: elastic)
  double damping = 0.0;             // c [N·m·s/rad] ≥ 0
  double friction = 0.0;            // F [N·m] ≥ 0
  double stick_angle = 8.726646e-3; // θ_s [rad] > 0: elastic give of the friction before sliding (0.5°)
  double stick_time = 2e-3;         // t_c [s] ≥ 0: damping of the friction's stick spring
  StickSlipFriction stick_slip() const { return {friction, stick_angle, stick_time}; }
};

struct TabulatedDofState {
  double x = 0.0;       // committed coordinate x_c [rad]
  double T = 0.0;       // committed elastic torque T_c [N·m]
  double anchor = 0.0;  // where the friction is stuck [rad]
};

class TabulatedDof {
 public:
  explicit TabulatedDof(TabulatedDofParams p);  // throws std::invalid_argument naming the parameter
  TabulatedDofState initial_state(double x0) const;  // on the loading curve: T = f(x0)
  double elastic(double x, const TabulatedDofState& s) const;  // T(x) given the history
  double torque(double x, double x_dot, const TabulatedDofState& s) const;
  void commit(double x, TabulatedDofState& s) const;
  bool hysteretic() const { return p_.hysteresis_slope > 0.0 || p_.unloading.has_value(); }

 private:
  TabulatedDofParams p_;
  StickSlipFriction friction_;
};

}  // namespace sim::mb
