#pragma once
// Mass flow of an ideal gas out of the bag: through a vent orifice (isentropic nozzle flow with a
// discharge coefficient) and through the fabric (porosity).
//
// Orifice, upstream (p_u, ρ_u) to downstream p_d, r = p_d/p_u (Anderson, Modern Compressible
// Flow, §5.4; the HSRI supplement's B1·sqrt(2ρP) is the same law with the approach-velocity
// factor B7 and written with the gauge pressure):
//   ṁ = C_d A sqrt( 2k/(k−1) · p_u ρ_u · [ r^(2/k) − r^((k+1)/k) ] ),   r ≥ r_c
//   choked for r < r_c = (2/(k+1))^(k/(k−1)) (0.528 for k = 1.4): r is held at r_c, the flow no
//   longer depends on p_d.
// The bracket is formed as r^(2/k)·(−expm1(((k−1)/k)·log1p(−Δp/p_u))) from Δp = p_u − p_d, so
// that as p_u → p_d it tends to the incompressible orifice C_d A sqrt(2 ρ_u Δp) without 0/0 or
// cancellation (digest D-6).
//
// Fabric: a Darcy law, the volume flux through the cloth proportional to the pressure difference,
//   ṁ = ρ_u · c · A · Δp     (c the permeability, m/(s·Pa); A the fabric area that leaks).
namespace sim::airbag {

// (2/(k+1))^(k/(k−1)).
double critical_pressure_ratio(double k);

// Orifice mass flow (kg/s) from upstream to downstream; 0 when p_u ≤ p_d.
double orifice_mass_flow(double discharge, double area, double k, double p_u, double rho_u, double p_d);

// Fabric leakage (kg/s); 0 when p_u ≤ p_d.
double fabric_leak(double permeability, double area, double p_u, double rho_u, double p_d);

}  // namespace sim::airbag
