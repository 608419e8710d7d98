#pragma once
// The collapsing column (driver) or panel (passenger) of the Wayne State airbag model (HSRI
// supplement §2.5; digest A14): once the bag's force on the column exceeds the collapse load FMAX,
// the column yields so that the force stays at FMAX. Each step, the torso's movement is divided
// between the bag (a fraction α) and the column (1 − α); α is what keeps the force at FMAX.
//
// The report names the iteration (convergence criterion FOREPS) but not its method (A14):
// bisection on α ∈ [0, 1], which needs only that the force after the step grows with α (the bag
// takes more of the movement) and always converges. α = 1 when the bag alone stays at or below
// FMAX; α = 0 when even a column taking all of the movement leaves the bag above it.
#include <functional>

namespace sim::airbag {

struct ColumnSplit {
  double alpha = 1.0;    // the bag's fraction of the torso's movement over the step
  double force = 0.0;    // N, the bag's force after the step at that α
  int iterations = 0;    // bisection halvings taken
  bool converged = true; // |force − FMAX| ≤ FOREPS (or α at a bound)
};

// force_after(α): the bag's force at the step's end with the column taking (1 − α) of the
// movement. Halves [0, 1] until |force − fmax| ≤ tolerance (at most 100 halvings).
ColumnSplit split_torso_movement(const std::function<double(double)>& force_after, double fmax, double tolerance);

}  // namespace sim::airbag
