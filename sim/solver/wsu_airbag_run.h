#pragma once
// The Wayne State airbag in a run (HSRI supplement §2.6, docs/airbag.md): the stages read F_T of
// the committed bag and push the ellipsoids that deflect the airbag plane; the accepted step
// advances the bag (wsu_bag.h).
//
// The airbag plane (the report's contact plane LBAGC, which the HSRI user had to move by hand
// with the occupant): ASSUMED fixed in S from the instant of contact, normal −a, through the bag's
// pole facing the occupant, p_A − R_τ a. Each named ellipsoid whose support point along a lies
// past it by δ > 0 gets η F_T / TNE along −a at that support point, η = min(δ/δ_eff, 1) (2.6-a),
// TNE the number of named ellipsoids. The plane is unbounded (no edge constant: A15).
#include <cstddef>

namespace sim::solver {

struct Model;
struct State;

// Initial bag states (before TBEG).
void initial_wsu_airbags(const Model& m, State& s);
// F_T and each ellipsoid's deflection at the current configuration.
void locate_wsu_airbag(const Model& m, State& s, size_t i);
// The prorated forces on the ellipsoids (after locate_wsu_airbag).
void wsu_airbag_force(const Model& m, State& s, size_t i);
// The accepted step's end: the bag advanced over dt (contact test, gas, column).
void commit_wsu_airbag(const Model& m, State& s, size_t i, double dt);

}  // namespace sim::solver
