#pragma once
// A uniform-pressure gas bag (a control volume: MADYMO's and LS-DYNA's airbag, the HSRI
// supplement's assumptions 2 and 3): inflator, vents, fabric porosity and an optional heat loss
// feeding one ideal gas (gas_state.h) in a bag of a given free volume.
//
// Unfolding. ASSUMED (the sources are silent on the folded bag): the bag holds its gas at the
// ambient pressure while the gas fills less than the free volume V_free (it unfolds, the fabric
// slack); once the gas would fill more, the fabric is taut, V = V_free and the pressure rises.
// V_free is the full volume less what occupants take away (bag_geometry.h).
//
// Energy (first law of the control volume): dU = h_in dm_in − h dm_out − Q̇ dt − p dV, with
// h = c_p T the specific enthalpy (the gas leaves at the bag's temperature, enters at the
// inflator's), Q̇ = h_c A (T − T_ambient).
//   taut:   V = V_free fixed over the flows: dU = h_in dm_in − h dm_out − Q̇ dt
//   slack:  p = p_ambient and V = (k−1)U/p_ambient: dU = (h_in dm_in − h dm_out − Q̇ dt)/k
//           (the rest is the work p_ambient dV of pushing the atmosphere aside).
//
// How it meets the integrator (the pattern of the joints' hysteresis and the belts' retractors:
// the stages read the committed state, the accepted step commits). Within a step the gas is
// compressed isentropically from its committed state: p = K/V_free^k, K = p_c V_c^k, at least
// p_ambient (the bag goes slack when it grows past the committed gas). This is exact for a
// sealed bag (no flow: p V^k = const is the adiabat) and makes the contact force a function of
// the occupants' configuration that the integrator resolves to its own accuracy; a rejected step
// changes nothing. commit() then moves the gas along the adiabat to the accepted V_free and
// integrates the flows over the step (RK4 substeps ≤ max_substep at that volume): the flows lag
// the mechanics by at most one step (operator splitting, first order in the step for the
// coupling of flow and motion, exact for each alone).
#include <string>
#include <vector>

#include "sim/airbag/gas_state.h"
#include "sim/airbag/inflator.h"

namespace sim::airbag {

struct Vent {
  std::string name;
  double area = 0.0;            // m²
  double discharge = 0.6;       // C_d
  double open_pressure = 0.0;   // Pa, gauge: the vent flows while p − p_ambient ≥ this (HSRI P_v)
};

struct GasBagParams {
  GasProperties gas;
  Inflator inflator;
  std::vector<Vent> vents;
  double full_volume = 0.0;       // m³
  double surface_area = 0.0;      // m², of the full bag (porosity and heat loss)
  double permeability = 0.0;      // m/(s·Pa), fabric leakage
  double heat_transfer = 0.0;     // W/(m²·K), h_c
  double max_substep = 1e-5;      // s, of the flow integration within a step
  // Throws std::invalid_argument naming the field: no volume, a vent larger than the bag's
  // surface, bad gas or inflator.
  void validate() const;
};

// What the bag holds and what has passed through it since deployment.
struct GasBagState {
  GasState gas;                   // volume: what the gas fills (slack: < the free volume)
  bool deployed = false;
  double t_deploy = 0.0;          // s
  double mass_in = 0.0, mass_out = 0.0;          // kg, ∫ṁ dt
  double enthalpy_in = 0.0, enthalpy_out = 0.0;  // J, ∫ h ṁ dt
  double heat_lost = 0.0;                        // J, ∫ Q̇ dt
};

// Rates at one state.
struct GasBagFlows {
  double inflow = 0.0;       // kg/s
  double vent = 0.0;         // kg/s, all vents
  double leak = 0.0;         // kg/s, fabric
  double heat = 0.0;         // W lost through the walls
  double outflow() const { return vent + leak; }
};

// The pressure (Pa, absolute) with the gas carried along its adiabat from the committed state
// to the free volume V_free: max(p_ambient, K / V_free^k). The ambient pressure before the gas
// arrives.
double pressure_at(const GasBagParams& p, const GasBagState& s, double V_free);
// The gas itself on that adiabat: what pressure_at's pressure is of.
GasState gas_at(const GasBagParams& p, const GasBagState& s, double V_free);

// The rates at time t with the gas in state `gas` (filling what it fills of V_free).
GasBagFlows flows_at(const GasBagParams& p, const GasBagState& s, const GasState& gas, double t, double V_free);

// Deploys the bag at time t (no-op once deployed).
void deploy(GasBagState& s, double t);

// Commits an accepted step ending at time t of length dt with free volume V_free: the adiabat to
// V_free, then the flows over [t − dt, t].
void commit(const GasBagParams& p, GasBagState& s, double t, double dt, double V_free);

}  // namespace sim::airbag
