#pragma once
// The contacted bag of the Wayne State airbag model (HSRI supplement UM-HSRI-77-20 §2.3; digest
// ../shared/digest/hsri-airbag.md §2.3, D-1, D-3, D-4, D-5): after the occupant's torso touches
// it, the bag deforms as if squeezed between two parallel plates 2 A1 apart (assumption 4), with a
// flat of length H on each plate. A1 follows the torso (wsu_bag.h); H and the gauge pressure P
// follow from
//
//   Ḣ = (D9 A2 − D8 A5) / (A2 A6 − A3 A5)      (2.3-a)
//   Ṗ = (D8 − A3 Ḣ) / A2                         (2.3-b)
//
// which is Cramer's rule for the mass balance  A2 Ṗ + A3 Ḣ = D8  (with Ȧ1 = −D10/2) and the
// membrane law  A5 Ṗ + A6 Ḣ = D9, i.e. d[P (2 A1 + H)] = D4 d ln(π A1 + H): the meridian π A1 + H
// stretches elastically (D-3). Volume D1 and its derivatives (D-4, both variants):
//   driver (sphere):     D1 = 4/3 π A1³ + ½ π A1 H²,  D2 = π H,  D3 = 2π A1² + π/4 H²,  D4 = 4 h E
//   passenger (cylinder): D1 = π L A1² + 2 L H A1,    D2 = 2 L,  D3 = π L A1 + L H,      D4 = h E
// with D2 A1 = ∂D1/∂H and 2 D3 = ∂D1/∂A1. The driver D1 leaves out the torus term (π²/2) A1² H —
// the report's model, kept (digest D-4).
//
// The gas is on the adiabat of the free bag, ρ = ρ0 (P̄/P̄0)^(1/k): the report's P_T^(1/k)/ρ_T
// with ρ_T = ρ0 (P_T/P̄0)^(1/k) is the free bag's P̄0^(1/k)/ρ0 (digest A4), so D8's leading factor
// is that constant and D13 = sqrt(2 ρ P) with D14's bar restored (A4). The vent D7 is the free
// bag's B1 with the bag's radius (2 A1 + H)/2 in the β⁴ term (D5 = B7 at that radius).
//
// The force on the torso (2.3-c): F_T = π/4 · P · H · G1 · G2, G2 = H (driver: P times the flat
// disc's area, D-5) or λ, the torso's width (passenger: P times the flat strip).
#include "sim/airbag/wsu_free_bag.h"

namespace sim::airbag {

struct WsuContactedState {
  double H = 0.0;  // m, length (driver: diameter) of the flat
  double P = 0.0;  // Pa, gauge
};

struct WsuContactedRates {
  double H_dot = 0.0, P_dot = 0.0;     // m/s, Pa/s
  double inflow = 0.0, outflow = 0.0;  // kg/s
};

// D1, D2·A1 (= ∂D1/∂H), D3 (= ½ ∂D1/∂A1) and D4 of the variant (E: the modulus in use).
double wsu_contacted_volume(const WsuBagParams& p, double A1, double H);
double wsu_volume_by_flat(const WsuBagParams& p, double A1, double H);
double wsu_half_volume_by_gap(const WsuBagParams& p, double A1, double H);
double wsu_contacted_membrane(const WsuBagParams& p, double E);
// The gas mass ρ(P) D1.
double wsu_contacted_mass(const WsuBagParams& p, double A1, const WsuContactedState& s);
// P (2 A1 + H) − D4 ln(π A1 + H): what the membrane law (2.3-a, b's second row) conserves (D-3).
double wsu_contacted_invariant(const WsuBagParams& p, double E, double A1, const WsuContactedState& s);

// The bag's flows and (2.3-a, b) at s, half gap A1 moving at A1_dot, inflow on or off, modulus E.
WsuContactedRates wsu_contacted_rates(const WsuBagParams& p, double E, bool inflating, double A1, double A1_dot,
                                      const WsuContactedState& s);

// Advances s over dt while A1 moves linearly from A1_from to A1_to (classical RK4 in substeps of
// at most 10 µs); the flows are averaged over dt into *mean (when given).
void wsu_contacted_step(const WsuBagParams& p, double E, bool inflating, double A1_from, double A1_to, double dt,
                        WsuContactedState& s, WsuContactedRates* mean = nullptr);

// (2.3-c) with G1 (the onset ramp, 0..1) and λ the torso's width (passenger): F_T = π/4 P H G1 G2.
double wsu_contact_force(const WsuBagParams& p, const WsuContactedState& s, double G1, double torso_width);

}  // namespace sim::airbag
