#pragma once
// Energy absorber: an axial element between two nodes that strokes in compression at a set load
// (SOM-TA 5.1: the inversion-tube diagonals of the CAMI A83-085 seat; helicopter-seat digest 2.1:
// the idealised crash tube, elastic up to the cutoff then constant load).
//
// Law (1-D elastic–plastic in the axial deformation δ = l − l₀, compression negative):
//   F = k·(δ + s)            axial force, tension positive; s ≥ 0 is the accumulated stroke
//   stroking when −F > F_c(s): the compressive force stays on the load–stroke curve F_c(s)
//   unloading and reloading elastic with slope k (parallel to the loading slope).
// With a table slope h = dF_c/ds the algorithmic tangent is k·h/(k + h).
// In extension the element is elastic with slope k (a stiff link) or slack (no force).
// Bottoming (helicopter-seat digest 2.1: the tube's stroke is finite): the stroke never exceeds
// s_max; once there, further compression is elastic at slope k (the crushed tube is solid), and
// unloading and reloading stay elastic with s = s_max. The force is continuous through bottoming
// and the tangent jumps from k·h/(k + h) to k, so Newton keeps its quadratic rate on either side.
#include <limits>

#include "sim/core/table.h"

namespace sim::fe {

struct AbsorberLaw {
  double stiffness = 0.0;  // k, N/m, elastic loading / unloading slope
  Table1D crush_force;     // F_c(s): compressive stroking force (N, > 0) against stroke s (m, from 0)
  bool slack_in_tension = false;
  double max_stroke = std::numeric_limits<double>::infinity();  // s_max, m (> 0): stroke at which it bottoms
};

// A fixed-load energy absorber (FLEA): strokes at `stroking_force` for any stroke.
AbsorberLaw fixed_load_absorber(double stroking_force, double stiffness);
// Throws std::invalid_argument naming the bad parameter (stiffness, crush_force, max_stroke).
void validate(const AbsorberLaw& law);

struct AbsorberResponse {
  double force = 0.0;    // N, tension positive
  double tangent = 0.0;  // dF/dδ, N/m
  double stroke = 0.0;   // trial stroke s, m
  bool bottomed = false; // s = s_max: the absorber no longer strokes
};

// (δ, committed stroke) -> (F, dF/dδ, trial stroke).
AbsorberResponse absorber_response(const AbsorberLaw& law, double deformation, double committed_stroke);

}  // namespace sim::fe
