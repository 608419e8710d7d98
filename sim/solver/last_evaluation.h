#pragma once
// The state an integrator's stage last evaluated the workspace at, so that the acceptance of a
// step can take an embedded pair's last stage (evaluated at the new state, which is the step's
// solution) instead of evaluating again (accept_evaluated_step, dynamics.h). Valid until anything
// else evaluates in the workspace or commits history: forget() then.
#include "sim/multibody/integrator.h"

namespace sim::solver {

class LastEvaluation {
 public:
  void record(double t, const mb::VecX& q, const mb::VecX& v) {
    t_ = t;
    q_ = q;
    v_ = v;
    valid_ = true;
  }
  void forget() { valid_ = false; }
  // Whether the workspace holds the evaluation at s (exactly: same t, q and v).
  bool holds(const mb::MbState& s) const { return valid_ && s.t == t_ && s.q == q_ && s.v == v_; }

 private:
  double t_ = 0.0;
  mb::VecX q_, v_;
  bool valid_ = false;
};

}  // namespace sim::solver
