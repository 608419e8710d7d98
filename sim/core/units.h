#pragma once
// Units at the deck boundary. Inside seatsim every number is SI: m, kg, s, N, Pa, J, rad.
//
// A deck says `units: SI` or `units: english`. A plain number takes the default unit of its
// quantity in that system (table below); a string "50 ft/s" carries its own unit, which must
// have the dimension of the quantity the key expects.
//
//   quantity              SI default        english default
//   length                m                 in
//   mass                  kg                lbf*s^2/in   ("slinch"; SOM-TA's lb-sec^2/in)
//   time                  s                 s
//   angle                 deg               deg          (plain angles are degrees in both)
//   velocity              m/s               in/s
//   acceleration          m/s^2             in/s^2
//   force                 N                 lbf
//   moment                N*m               lbf*in
//   stress                Pa                psi
//   ... (see quantity_info() and docs/deck.md for the full list)
//
// The unit "g" is the system's gravity: 9.80665 m/s^2 in SI decks, 386.09 in/s^2 in english
// decks (SOM-TA's value), and the default gravity of a deck is 1 g. "lb" means pound-force,
// as in SOM-TA; pound-mass is "lbm".
#include <string>
#include <string_view>

namespace sim {

inline constexpr double kInch = 0.0254;                    // m
inline constexpr double kFoot = 12.0 * kInch;              // m
inline constexpr double kPoundForce = 4.4482216152605;     // N
inline constexpr double kPoundMass = 0.45359237;           // kg
inline constexpr double kStandardGravity = 9.80665;        // m/s^2
inline constexpr double kEnglishGravity = 386.09 * kInch;  // m/s^2, SOM-TA's g = 386.09 in/s^2
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;             // rad

enum class UnitSystem { SI, English };

// Exponents of length, mass, time, angle and temperature. Angle is tracked as its own dimension so that
// "deg" and "rad" convert and "N*m/rad" differs from "N*m".
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  int angle = 0;
  int temperature = 0;  // K: the gas of an airbag (sim/airbag)
  bool operator==(const Dimension&) const = default;
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int n) const;
  std::string str() const;  // e.g. "L M T^-2"
};

// A parsed unit: value_in_si = value * factor.
struct Unit {
  double factor = 1.0;
  Dimension dim;
};

// Parses "m", "in", "lbf*in/rad", "N·s/m", "lbf*s^2/in", "1/in", "%", "g", "kN", "ft/s" ...
// Throws std::invalid_argument with a message naming the unknown piece.
Unit parse_unit(std::string_view text, UnitSystem system);

enum class Quantity {
  Dimensionless,
  Length,
  InverseLength,
  Area,
  SecondMomentOfArea,
  Volume,
  Mass,
  Time,
  Frequency,
  Angle,
  Velocity,
  Acceleration,
  AngularVelocity,
  AngularAcceleration,
  Force,
  Moment,
  LinearStiffness,
  LinearDamping,
  RotationalStiffness,
  RotationalDamping,
  Inertia,
  Stress,
  Energy,
  Density,
  Jerk,          // used by the DRI/pulse checks (m/s^3)
  InverseAngle,  // exponent of an exponential moment-angle law (1/rad)
  MassFlow,      // airbag inflator and vents (kg/s)
  Temperature,   // K in both systems (airbag gas)
  SpecificGasConstant,  // R = cp − cv of a gas, J/(kg·K)
  FabricPermeability,   // airbag fabric leakage: volume flux per unit area and pressure, m/(s·Pa)
  HeatTransferCoefficient,  // W/(m²·K)
};

// The last enumerator, for loops over every quantity.
inline constexpr Quantity kLastQuantity = Quantity::HeatTransferCoefficient;

struct QuantityInfo {
  const char* name;          // "force"
  Dimension dim;
  const char* si_unit;       // default in SI decks and the unit of channels: "N"
  const char* english_unit;  // default in english decks: "lbf"
};

const QuantityInfo& quantity_info(Quantity q);

// Factor from the default unit of q in `system` to SI.
double default_factor(Quantity q, UnitSystem system);

// The name of a unit system as written in a deck ("SI", "english").
const char* unit_system_name(UnitSystem system);

}  // namespace sim
