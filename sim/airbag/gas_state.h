#pragma once
// The gas of a uniform-pressure airbag (a control volume): a calorically perfect ideal gas,
//   p V = m R T,   U = m c_v T,   c_v = R/(k − 1),   c_p = k R/(k − 1),
// so p = (k − 1) U / V. The state is (m, U, V): mass, internal energy and the volume the gas
// fills; the pressure is the same everywhere in the bag (HSRI supplement §2.0, assumption 2).
namespace sim::airbag {

struct GasProperties {
  double k = 1.4;                // ratio of specific heats c_p/c_v, > 1
  double R = 287.05;             // specific gas constant, J/(kg·K) (air)
  double p_ambient = 101325.0;   // Pa, the atmosphere around the bag
  double T_ambient = 293.15;     // K, of the atmosphere and the bag's walls
  double cv() const { return R / (k - 1.0); }
  double cp() const { return k * R / (k - 1.0); }
  // Throws std::invalid_argument naming the field (k ≤ 1, R, p or T not positive and finite).
  void validate() const;
};

struct GasState {
  double mass = 0.0;    // kg
  double energy = 0.0;  // J, internal energy U
  double volume = 0.0;  // m³, the volume the gas fills (≤ the bag's free volume)
};

// p = (k − 1) U / V; the ambient pressure for a bag holding no gas (V = 0).
double pressure(const GasProperties& gas, const GasState& s);
// T = U / (m c_v); the ambient temperature for a bag holding no gas.
double temperature(const GasProperties& gas, const GasState& s);
// ρ = m / V; 0 for a bag holding no gas.
double density(const GasState& s);

}  // namespace sim::airbag
