#pragma once
// Sprague–Geers magnitude, phase and combined errors of a computed curve c against a measured
// curve m on one time grid (Sprague & Geers, "A spectral-element method for modelling
// cavitation in transient fluid-structure interaction", Int. J. Numer. Meth. Engng 60 (2004);
// the form the roadside-safety V&V procedure NCHRP Web-Only Document 179 uses):
//   M = sqrt(I_cc / I_mm) − 1,  P = arccos(I_mc / sqrt(I_mm I_cc)) / π,  C = sqrt(M² + P²),
// with I_xy = ∫ x(t) y(t) dt over the grid (trapezoidal rule).
#include <span>

#include "sim/core/correlation.h"  // SpragueGeers

namespace sim {

// Throws std::invalid_argument for sizes that differ, fewer than 2 points, time that does not
// increase, or a measured or computed curve that is zero everywhere (no phase then).
SpragueGeers sprague_geers(std::span<const double> time, std::span<const double> measured,
                           std::span<const double> computed);

}  // namespace sim
