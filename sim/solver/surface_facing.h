#pragma once
// A flat surface whose normal points away from everything it can touch: its corners were given
// in the order that turns (P2 − P1) × (P3 − P2) away from the occupant, so the bodies meant to
// strike it start behind it and it never pushes on them (the first bulkhead-airbag-belt deck).
// The contact laws cannot tell this from a body that is simply far away, so it is a warning, at
// the start of the pulse in `run` and on the deck's placement in `check`.
#include <vector>

#include "sim/core/verdict.h"
#include "sim/solver/model.h"

namespace sim::solver {

// One warning (id "surface.faces_away", where "surface <name>") per corner- or node-defined
// surface with contacts whose ellipsoid centres over the face (projecting inside it) all lie behind
// its plane, at the state's positions (fwd_position done).
std::vector<ModelWarning> surfaces_facing_away(const Model& m, const struct State& s);

}  // namespace sim::solver
