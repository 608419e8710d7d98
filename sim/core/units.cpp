#include "sim/core/units.h"

#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace sim {

Dimension Dimension::operator*(const Dimension& o) const {
  return {length + o.length, mass + o.mass, time + o.time, angle + o.angle, temperature + o.temperature};
}
Dimension Dimension::operator/(const Dimension& o) const {
  return {length - o.length, mass - o.mass, time - o.time, angle - o.angle, temperature - o.temperature};
}
Dimension Dimension::pow(int n) const { return {length * n, mass * n, time * n, angle * n, temperature * n}; }

std::string Dimension::str() const {
  std::string out;
  auto add = [&out](const char* sym, int e) {
    if (e == 0) return;
    if (!out.empty()) out += ' ';
    out += sym;
    if (e != 1) out += "^" + std::to_string(e);
  };
  add("L", length);
  add("M", mass);
  add("T", time);
  add("A", angle);
  add("K", temperature);
  return out.empty() ? "1" : out;
}

namespace {

constexpr Dimension kL{1, 0, 0, 0};
constexpr Dimension kM{0, 1, 0, 0};
constexpr Dimension kT{0, 0, 1, 0};
constexpr Dimension kA{0, 0, 0, 1};
constexpr Dimension kOne{0, 0, 0, 0};
constexpr Dimension kForce{1, 1, -2, 0};
constexpr Dimension kStress{-1, 1, -2, 0};
constexpr Dimension kEnergy{2, 1, -2, 0};

struct Atom {
  std::string_view symbol;
  double factor;
  Dimension dim;
};

// Every unit symbol a deck may use. "g" is handled apart because it depends on the system.
constexpr std::array kAtoms = {
    Atom{"m", 1.0, kL},           Atom{"cm", 1e-2, kL},
    Atom{"mm", 1e-3, kL},         Atom{"km", 1e3, kL},
    Atom{"in", kInch, kL},        Atom{"ft", kFoot, kL},
    Atom{"kg", 1.0, kM},          Atom{"lbm", kPoundMass, kM},
    Atom{"slug", kPoundForce / kFoot, kM},
    Atom{"slinch", kPoundForce / kInch, kM},
    Atom{"K", 1.0, {0, 0, 0, 0, 1}},
    Atom{"W", 1.0, {2, 1, -3, 0}},
    Atom{"s", 1.0, kT},           Atom{"ms", 1e-3, kT},
    Atom{"us", 1e-6, kT},         Atom{"min", 60.0, kT},
    Atom{"Hz", 1.0, {0, 0, -1, 0}},
    Atom{"kHz", 1e3, {0, 0, -1, 0}},
    Atom{"N", 1.0, kForce},       Atom{"kN", 1e3, kForce},
    Atom{"lbf", kPoundForce, kForce},
    Atom{"lb", kPoundForce, kForce},
    Atom{"kip", 1e3 * kPoundForce, kForce},
    Atom{"Pa", 1.0, kStress},     Atom{"kPa", 1e3, kStress},
    Atom{"MPa", 1e6, kStress},    Atom{"GPa", 1e9, kStress},
    Atom{"psi", kPoundForce / (kInch * kInch), kStress},
    Atom{"ksi", 1e3 * kPoundForce / (kInch * kInch), kStress},
    Atom{"J", 1.0, kEnergy},      Atom{"kJ", 1e3, kEnergy},
    Atom{"rad", 1.0, kA},         Atom{"deg", kDegree, kA},
    Atom{"%", 0.01, kOne},        Atom{"1", 1.0, kOne},
};

bool is_separator(char c) { return c == '*' || c == '/' || c == ' '; }

// Splits "lbf*s^2/in" into atoms with signed exponents. "·" (UTF-8 middle dot) counts as '*'.
std::string normalise(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (static_cast<unsigned char>(text[i]) == 0xC2 && i + 1 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) == 0xB7) {
      out += '*';
      ++i;
    } else {
      out += text[i];
    }
  }
  // Collapse blanks around operators; a blank between two atoms means multiplication.
  std::string collapsed;
  for (size_t i = 0; i < out.size(); ++i) {
    char c = out[i];
    if (c == ' ') {
      bool prev_op = collapsed.empty() || collapsed.back() == '*' || collapsed.back() == '/';
      size_t j = i;
      while (j < out.size() && out[j] == ' ') ++j;
      bool next_op = j >= out.size() || out[j] == '*' || out[j] == '/' || out[j] == '^';
      if (!prev_op && !next_op) collapsed += '*';
      i = j - 1;
      continue;
    }
    collapsed += c;
  }
  return collapsed;
}

Unit atom_unit(std::string_view symbol, UnitSystem system, std::string_view whole) {
  if (symbol == "g" || symbol == "G") {
    const double g = system == UnitSystem::English ? kEnglishGravity : kStandardGravity;
    return {g, {1, 0, -2, 0}};
  }
  for (const Atom& a : kAtoms)
    if (a.symbol == symbol) return {a.factor, a.dim};
  if (symbol == whole) throw std::invalid_argument("unknown unit '" + std::string(symbol) + "'");
  throw std::invalid_argument("unknown unit '" + std::string(symbol) + "' in '" + std::string(whole) + "'");
}

}  // namespace

Unit parse_unit(std::string_view text, UnitSystem system) {
  const std::string s = normalise(text);
  if (s.empty()) throw std::invalid_argument("empty unit");
  Unit result;
  int sign = +1;  // -1 for the atom right after '/': read left to right, so a/b*c = a*c/b
  size_t i = 0;
  bool expect_atom = true;
  while (i < s.size()) {
    if (s[i] == '*') {
      if (expect_atom) throw std::invalid_argument("misplaced '*' in unit '" + std::string(text) + "'");
      sign = +1;
      expect_atom = true;
      ++i;
      continue;
    }
    if (s[i] == '/') {
      if (expect_atom && i != 0) throw std::invalid_argument("misplaced '/' in unit '" + std::string(text) + "'");
      sign = -1;
      expect_atom = true;
      ++i;
      continue;
    }
    size_t j = i;
    while (j < s.size() && !is_separator(s[j]) && s[j] != '^') ++j;
    const std::string_view symbol(s.data() + i, j - i);
    int exponent = 1;
    if (j < s.size() && s[j] == '^') {
      size_t k = j + 1;
      if (k < s.size() && s[k] == '-') ++k;
      size_t digits = k;
      while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
      if (k == digits || k - digits > 2) throw std::invalid_argument("bad exponent in unit '" + std::string(text) + "'");
      exponent = std::stoi(std::string(s.substr(j + 1, k - j - 1)));  // at most two digits: no overflow
      j = k;
    }
    const Unit atom = atom_unit(symbol, system, text);
    const int e = sign * exponent;
    result.factor *= std::pow(atom.factor, e);
    result.dim = result.dim * atom.dim.pow(e);
    expect_atom = false;
    i = j;
  }
  if (expect_atom) throw std::invalid_argument("unit '" + std::string(text) + "' ends with an operator");
  return result;
}

const QuantityInfo& quantity_info(Quantity q) {
  static const std::array<QuantityInfo, 31> table = {{
      {"dimensionless", kOne, "1", "1"},
      {"length", kL, "m", "in"},
      {"inverse length", {-1, 0, 0, 0}, "1/m", "1/in"},
      {"area", {2, 0, 0, 0}, "m^2", "in^2"},
      {"second moment of area", {4, 0, 0, 0}, "m^4", "in^4"},
      {"volume", {3, 0, 0, 0}, "m^3", "in^3"},
      {"mass", kM, "kg", "lbf*s^2/in"},
      {"time", kT, "s", "s"},
      {"frequency", {0, 0, -1, 0}, "Hz", "Hz"},
      {"angle", kA, "deg", "deg"},
      {"velocity", {1, 0, -1, 0}, "m/s", "in/s"},
      {"acceleration", {1, 0, -2, 0}, "m/s^2", "in/s^2"},
      {"angular velocity", {0, 0, -1, 1}, "rad/s", "rad/s"},
      {"angular acceleration", {0, 0, -2, 1}, "rad/s^2", "rad/s^2"},
      {"force", kForce, "N", "lbf"},
      {"moment", kEnergy, "N*m", "lbf*in"},
      {"linear stiffness", {0, 1, -2, 0}, "N/m", "lbf/in"},
      {"linear damping", {0, 1, -1, 0}, "N*s/m", "lbf*s/in"},
      {"rotational stiffness", {2, 1, -2, -1}, "N*m/rad", "lbf*in/rad"},
      {"rotational damping", {2, 1, -1, -1}, "N*m*s/rad", "lbf*in*s/rad"},
      {"moment of inertia", {2, 1, 0, 0}, "kg*m^2", "lbf*in*s^2"},
      {"stress", kStress, "Pa", "psi"},
      {"energy", kEnergy, "J", "lbf*in"},
      {"density", {-3, 1, 0, 0}, "kg/m^3", "lbf*s^2/in^4"},
      {"jerk", {1, 0, -3, 0}, "m/s^3", "in/s^3"},
      {"inverse angle", {0, 0, 0, -1}, "1/rad", "1/rad"},
      {"mass flow", {0, 1, -1, 0}, "kg/s", "lbf*s/in"},
      {"temperature", {0, 0, 0, 0, 1}, "K", "K"},
      {"specific gas constant", {2, 0, -2, 0, -1}, "J/kg/K", "in^2/s^2/K"},
      {"fabric permeability", {2, -1, 1, 0}, "m/s/Pa", "in/s/psi"},
      {"heat transfer coefficient", {0, 1, -3, 0, -1}, "W/m^2/K", "lbf/in/s/K"},
  }};
  return table.at(static_cast<size_t>(q));
}

double default_factor(Quantity q, UnitSystem system) {
  const QuantityInfo& info = quantity_info(q);
  return parse_unit(system == UnitSystem::SI ? info.si_unit : info.english_unit, system).factor;
}

const char* unit_system_name(UnitSystem system) { return system == UnitSystem::SI ? "SI" : "english"; }

}  // namespace sim
