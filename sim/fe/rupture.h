#pragma once
// Rupture of a beam element: the optional law that opens an element when its material or a fitting
// at one of its ends reaches what it can carry, so that a seat that breaks is computed breaking
// instead of an elastic member carrying several times its strength.
//
// The law is checked on every committed (converged) state. A beam opens at one end when
//   - a section point of that end reaches the rupture strain, |ε| = |σ/E + εp| ≥ ε_r, or
//   - a section point reaches the rupture stress, |σ| ≥ σ_r, or
//   - the fitting at that end carries its allowable load: fitting factor · |F_end| ≥ P_allow.
// From the next solve on, the element carries nothing (no force, no stiffness); its lumped mass
// stays on its nodes. The state that reached the law is an equilibrium with the element still
// carrying its load: the rupture is resolved to one step (one load increment, one time step), and
// the load it carried redistributes over the next one.
//
// A node left with no intact element cannot be placed by a quasi-static solve: its free DoFs are
// held where it broke (the dynamic seat moves it with its mass). Its rotations are held as soon as
// it has no intact beam (an absorber carries no moment).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/fe/beam_element.h"
#include "sim/fe/material.h"
#include "sim/fe/section.h"

namespace sim::fe {

struct FittingLaw {
  double allowable_load = 0.0;  // N, magnitude of the end force
  double fitting_factor = 1.0;  // on the load before comparing (14 CFR 25.625: 1.15)
};

struct RuptureLaw {
  std::optional<double> strain;  // ε_r, 1
  std::optional<double> stress;  // σ_r, Pa
  std::array<std::optional<FittingLaw>, 2> fitting;  // at end i, end j
  bool any() const { return strain || stress || fitting[0] || fitting[1]; }
};

enum class RuptureCause { Strain, Stress, Fitting };
const char* to_string(RuptureCause cause);

struct Rupture {
  int beam = 0;      // beam index
  int end = 0;       // 0: end i, 1: end j
  RuptureCause cause = RuptureCause::Strain;
  double value = 0.0;  // what reached the limit: strain 1, stress Pa, factored fitting load N
  double limit = 0.0;  // in the same unit
  double time = 0.0;   // s, of the committed state that reached it
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // the element's pull on the node at that end, W, N
  double y = 0.0, z = 0.0;  // section point (strain, stress), element axes, m
};

// Keeps in `worst` the rupture furthest past its limit (value / limit); the earlier one on a tie.
void keep_worst(std::optional<Rupture>& worst, const Rupture& candidate);

// The committed trial of one beam against its law: the cause whose value exceeds its limit by the
// largest ratio, at the end and section point where it does; empty if none is reached.
// `end_force_W`: the element's force on the node at each end, W (a fitting carries its magnitude).
std::optional<Rupture> check_rupture(const RuptureLaw& law, const Section& section, const Material& material,
                                     const BeamTrial& trial,
                                     const std::array<Eigen::Vector3d, 2>& end_force_W);

}  // namespace sim::fe
