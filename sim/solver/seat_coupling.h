#pragma once
// The finite-element seat coupled to the occupants (SOM-TA 3.1, 4.3). By default a massless seat
// in quasi-static equilibrium in the sled frame S, solved at every accepted occupant step under
// the occupants' loads, which follow the seat's deflection inside the equilibrium iterations
// (solve_seat in dynamics.cpp; docs/seat-fe.md, "Coupling to the occupants"); with
// `coupling: dynamic`, a seat with its lumped masses (advance_seat):
//
//   occupant step n  ── cushion forces on seat_nodes surfaces, belt-anchor forces ──▶ nodal loads
//   seat solve at n  ── deformed node positions ──▶ cushion planes and anchors, loads again ──▶ …
//
// Before the pulse, the supports' prescribed motions (floor warping, 14 CFR 25.562 Test 2) are
// applied over their warp_duration; seat time is t_seat = warp_time + t.
#include <optional>

#include "sim/fe/seat_builder.h"
#include "sim/fe/seat_model.h"
#include "sim/spec/deck_spec.h"

namespace sim::solver {

struct SeatCouplingModel {
  fe::SeatModel fe;
  double warp_time = 0.0;            // s, seat time at which the pulse starts
  std::vector<int> support_node;     // (nsupport) node indices, for the reaction channels
  std::vector<int> support_id;       // (nsupport) node ids
  std::vector<int> recorded_node;    // node indices with displacement channels (node: record)
  std::vector<int> load_dofs;        // DoFs the occupants' load on the seat depends on (build_model)
  bool extrapolate = true;
  // seat.coupling: dynamic — the seat's lumped masses move by explicit central differences
  // (fe::step_explicit) in substeps of each occupant step, under the occupants' loads, its own
  // weight and the sled's d'Alembert load; mass-proportional damping c (1/s).
  bool dynamic = false;
  double mass_damping = 0.0;           // each solve starts from the last rate extrapolated (fe::SolveOptions)
  // seat.static_collapse: the reference loads (6·nnode, N and N·m in S at λ = 1) and the driven DoF.
  struct StaticCollapse {
    Eigen::VectorXd reference_load;
    // The load at λ = 1: the resultant of the reference forces (N), or of the reference moments
    // (N·m) when there is no force.
    double reference_resultant = 0.0;
    std::string reference_unit = "N";  // "N" or "N*m"
    int control_dof = 0;               // 6·node index + axis
    std::string control;               // "node 12 x"
    // m, displacements of the driven DoF from where the warp left it: `to`, then each of `then_to`,
    // each reached in `steps` equal increments (then_to may go back: unloading).
    std::vector<double> targets;
    int steps = 0;
  };
  std::optional<StaticCollapse> static_collapse;
  // What the margins of safety compare with (sim/core/structure_result.h), per beam in fe order.
  struct BeamDesign {
    int element = 0;             // deck id
    std::string material, section;
    bool declared_elastic = false;       // elastic: true, or a material without yield1
    AllowablesSpec allowables;
    std::optional<double> curve_yield;   // the material curve's yield1, Pa
  };
  std::vector<BeamDesign> beam_design;
  std::vector<LoadAllowableSpec> support_allowable;  // (nsupport)
  // The fittings at beam ends (elements[].fitting_i|j), in element order: margins against their end
  // force, and a rupture law on the beam when they break.
  struct Fitting {
    int beam = 0;     // fe beam index
    int end = 0;      // 0: i, 1: j
    int element = 0;  // deck id
    FittingSpec spec;
  };
  std::vector<Fitting> fittings;
  // seat.permanent_set, with node indices.
  struct PermanentSetPoint {
    PermanentSetSpec::Point spec;
    int node = 0;  // node index
  };
  std::vector<PermanentSetPoint> permanent_set;
  int unload_steps = 10;
};

// Deck seat (SI, sled frame) -> FE seat model. Throws InputError naming the element or node.
SeatCouplingModel build_seat_coupling(const SeatSpec& seat, const std::string& deck_file);

// Floor warping: the prescribed support motions, applied in `steps` increments before t = 0.
void apply_floor_warp(const SeatCouplingModel& m, fe::SeatState& s, int steps = 10);

}  // namespace sim::solver
