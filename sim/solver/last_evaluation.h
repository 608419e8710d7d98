#pragma once
// The state the workspace (State's evaluate() fields) holds the evaluation of, with the history as
// committed: recorded by an integrator's stage, and by a step's acceptance, which leaves the
// evaluation at the accepted state (dynamics.h). A stage, a sample or an acceptance at that state
// then takes it instead of evaluating again (an embedded pair's last stage is at its solution).
// Valid until anything else evaluates in the workspace: forget() then.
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
  // Whether the workspace holds the evaluation at (t, q, v), exactly.
  bool holds(double t, const mb::VecX& q, const mb::VecX& v) const { return valid_ && t == t_ && q == q_ && v == v_; }
  bool holds(const mb::MbState& s) const { return holds(s.t, s.q, s.v); }

 private:
  double t_ = 0.0;
  mb::VecX q_, v_;
  bool valid_ = false;
};

}  // namespace sim::solver
