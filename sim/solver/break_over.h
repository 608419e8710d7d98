#pragma once
// A seat back that breaks over at a set moment (docs/seat-in-front.md): a rigid-plastic hinge.
// Below the break-over moment M_b the back is rigid; when the moment of the occupants' contact
// forces about its pivot exceeds M_b, the back turns forward until that moment is M_b again, and
// it never turns back (no springback: the hinge is plastic, the back rigid). The turn is found at
// the accepted steps with the occupants held there, as the quasi-static seat is (docs/solver.md):
// the back is massless, so its moment is held at M_b while it turns.
#include <functional>

namespace sim::solver {

// The break-over angle after a step: `phi` (rad, ≥ 0, the angle so far) if moment_at(phi) ≤ M_b,
// else the angle in [phi, phi + max_turn] where moment_at = M_b (bisection to `tolerance` rad;
// the moment falls as the back turns away from the bodies pushing it), or phi + max_turn when the
// moment still exceeds M_b there (the back lies flat).
double break_over_angle(double phi, double break_over_moment, const std::function<double(double)>& moment_at,
                        double max_turn, double tolerance = 1e-9);

}  // namespace sim::solver
