#pragma once
// The free-expanding bag of the Wayne State airbag model, as the HSRI 3-D CVS supplement gives it
// (UM-HSRI-77-20 §2.1; digest ../shared/digest/hsri-airbag.md §2.1, D-1, D-2, D-6). Before the
// occupant touches it the bag grows radially (assumption 1), its pressure uniform (2), the gas
// adiabatic (3), its wall a linear-elastic thin shell (5):
//
//   Ṙ = [ P̄0^(1/k)/ρ0 · ( C − B1·sqrt(2 ρ P) ) ] / [ −(B2/k) P̄^(1/k − 1) (B5/B4) + π B3 R P̄^(1/k) ]   (2.1-a)
//   Ṗ = −(B5/B4) Ṙ                                                                                  (2.1-b)
//
// P gauge, P̄ = P + 1 atm absolute, ρ = ρ0 (P̄/P̄0)^(1/k); driver (sphere): B2 = 4/3 π R³, B3 = 4R,
// B8 = 2hE; passenger (cylinder of length L): B2 = π L R², B3 = 2L, B8 = hE; B4 = R/B8,
// B5 = P/B8 − 1/R. The leading factor is P̄0^(1/k)/ρ0, with the bar the OCR lost (digest A4: the
// mass balance D-1 requires it). (2.1-a) is the mass balance dm/dt = C − ṁ_out of m = ρ B2 and
// (2.1-b) the membrane law d(P R) = B8 dR/R (D-2).
//
// The vent (2.1, B1), open while P ≥ P_v:
//   ṁ_out = A β Y sqrt(2 ρ P),   Y² = k/(k−1) · B6^(2/k) (1 − B6^((k−1)/k)) (1 − B7) / ((1 − B6)(1 − B7 B6^(2/k)))
// with B6 = 1 atm/P̄ and B7 = A²/(π² R⁴). As printed it is not limited at the critical pressure
// ratio (the supplement has no choked branch; kept as printed). Y² is formed from log B6 =
// −log1p(P/1 atm) with expm1, so that as P → 0 it tends to (1 − B7)/(1 − B7) = 1 without 0/0 (D-6).
//
// Only the free bag (§2.1) is here: contact detection (2.2), the contacted bag (2.3), bottoming
// (2.4), the collapsing column (2.5) and the force on the occupant (2.6) are not yet done
// (docs/airbag.md).
namespace sim::airbag {

enum class WsuVariant { Driver, Passenger };  // NFLAG 1, 2

struct WsuBagParams {
  WsuVariant variant = WsuVariant::Driver;
  double rho0 = 0.0;            // kg/m³, initial gas density
  double R0 = 0.0;              // m, initial radius
  double P0 = 0.0;              // Pa, initial gauge pressure
  double h = 0.0, E = 0.0;      // m, Pa: membrane thickness and Young's modulus
  double t_begin = 0.0;         // s, TBEG: inflation starts
  double inflow = 0.0;          // kg/s, C, from TBEG to TIEG
  double t_inflow_end = 0.0;    // s, TIEG
  double k = 1.4;
  double length = 0.0;          // m, L (passenger)
  double vent_pressure = 0.0;   // Pa gauge, P_v
  double vent_area = 0.0;       // m², A
  double discharge = 0.0;       // β (Table 1's B)
  double p_atm = 101325.0;      // Pa, 1 atmosphere
  // Throws std::invalid_argument naming the field (Table 1's symbol).
  void validate() const;
  double membrane() const;      // B8, N/m
  double volume(double R) const;  // B2, m³
};

struct WsuFreeState {
  double t = 0.0;  // s
  double R = 0.0;  // m
  double P = 0.0;  // Pa, gauge
};

struct WsuFreeRates {
  double R_dot = 0.0, P_dot = 0.0;  // m/s, Pa/s
  double inflow = 0.0, outflow = 0.0;  // kg/s
};

WsuFreeState wsu_initial_state(const WsuBagParams& p);
// ρ = ρ0 (P̄/P̄0)^(1/k).
double wsu_density(const WsuBagParams& p, double P);
// The gas mass ρ B2.
double wsu_gas_mass(const WsuBagParams& p, const WsuFreeState& s);
// Y² of B1 (1 at P = 0).
double wsu_expansion_factor_squared(const WsuBagParams& p, double R, double P);
// (2.1-a, b) and the flows at s.
WsuFreeRates wsu_free_rates(const WsuBagParams& p, const WsuFreeState& s);
// One classical RK4 step of (R, P) over dt (inactive before TBEG).
void wsu_free_step(const WsuBagParams& p, WsuFreeState& s, double dt);

}  // namespace sim::airbag
