#include "sim/testdata/isomme_code.h"

#include <cstdio>
#include <vector>

#include "sim/core/dotted_name.h"

namespace sim {

namespace {

std::optional<char> direction(const std::string& axis) {
  if (axis == "x") return 'X';
  if (axis == "y") return 'Y';
  if (axis == "z") return 'Z';
  if (axis == "res") return 'R';
  return std::nullopt;
}

std::string two_digits(int n) {
  char text[8];
  std::snprintf(text, sizeof text, "%02d", n % 100);
  return text;
}

// Test object 1; position, main location (4), fine locations 1-2 (4), fine location 3 (2),
// dimension (2), direction, filter class 0 (the channels are exported as solved).
std::string code(int position, const std::string& main, const std::string& fine, const std::string& dummy,
                 const std::string& dimension, char dir) {
  return "1" + std::to_string(position) + main + fine + dummy + dimension + std::string(1, dir) + "0";
}

struct Part {
  const char* name;  // seatsim's accelerometer, load cell or arc beam name
  const char* main;
  const char* fine;
};

// The accelerometers criteria read (criteria_roles.cpp) and their main locations.
const Part kAccelerometers[] = {{"head", "HEAD", "0000"}, {"chest", "CHST", "0000"}, {"pelvis", "PELV", "0000"},
                                {"seat_pan", "SEAT", "0000"}};
// Load cells, and the 2-D occupant's arc beams that stand in for them.
const Part kLoadCells[] = {{"neck", "NECK", "UP00"},         {"lumbar", "LUSP", "0000"}, {"lumbar_spine", "LUSP", "0000"},
                           {"femur_left", "FEMR", "LE00"},   {"femur_right", "FEMR", "RI00"}};

std::optional<IsoMmeChannelCode> occupant_code(const std::vector<std::string>& p, const IsoMmeCodeContext& c) {
  const auto position = c.positions.find(p[0]);
  if (position == c.positions.end()) return std::nullopt;
  const auto dummy_it = c.dummies.find(p[0]);
  const std::string dummy = dummy_it == c.dummies.end() ? "00" : dummy_it->second;
  const std::string location = p[0] + " " + p[1];
  if (p[2] == "accel")
    for (const Part& a : kAccelerometers)
      if (p[1] == a.name)
        if (const std::optional<char> d = direction(p[3]))
          return IsoMmeChannelCode{code(position->second, a.main, a.fine, dummy, "AC", *d), location};
  if (p[2] != "force" && p[2] != "moment") return std::nullopt;
  const std::string dimension = p[2] == "force" ? "FO" : "MO";
  for (const Part& l : kLoadCells) {
    if (p[1] != l.name) continue;
    // An arc beam's axial force is the load cell's z, its bending moment the cell's y (criteria_roles.cpp).
    const std::optional<char> d = p[3] == "axial" ? std::optional<char>('Z') : p[3] == "bending" ? 'Y' : direction(p[3]);
    if (d && *d != 'R') return IsoMmeChannelCode{code(position->second, l.main, l.fine, dummy, dimension, *d), location};
  }
  return std::nullopt;
}

// belt.<belt>.lap.force (B6) and belt.<belt>.<strap>.force (B3): the tension, a resultant.
std::optional<IsoMmeChannelCode> belt_code(const std::vector<std::string>& p, const IsoMmeCodeContext& c,
                                           std::map<std::string, int>& counters) {
  if (p.size() != 4 || p[3] != "force") return std::nullopt;
  const auto occupant = c.belt_occupants.find(p[1]);
  if (occupant == c.belt_occupants.end()) return std::nullopt;
  const int position = c.positions.at(occupant->second);
  const std::string kind = p[2] == "lap" ? "B6" : "B3";
  const int n = counters[occupant->second + kind]++;
  return IsoMmeChannelCode{code(position, "SEBE", kind + two_digits(n), "00", "FO", 'R'),
                           occupant->second + " belt " + p[1] + " " + p[2]};
}

}  // namespace

std::optional<IsoMmeChannelCode> isomme_code_for(const std::string& name, const IsoMmeCodeContext& context,
                                                 std::map<std::string, int>& counters) {
  const std::vector<std::string> p = split_dots(name);
  if (p.size() == 3 && p[0] == "sled" && p[1] == "accel")
    if (const std::optional<char> d = direction(p[2])) return IsoMmeChannelCode{code(0, "SLED", "0000", "00", "AC", *d), "sled"};
  // seat.reaction.n<id>.force.<axis>: a seat leg's floor reaction, as a leg load cell reads it.
  if (p.size() == 5 && p[0] == "seat" && p[1] == "reaction" && p[3] == "force")
    if (const std::optional<char> d = direction(p[4]); d && *d != 'R') {
      const std::string leg = "seat leg " + p[2];
      if (!counters.count(leg)) {  // the legs numbered in the order met, the first 00
        const int n = counters["seat legs"]++;
        counters[leg] = n;
      }
      return IsoMmeChannelCode{code(0, "SEAT", "LG" + two_digits(counters[leg]), "00", "FO", *d), leg};
    }
  if (p.size() == 4 && p[0] == "belt") return belt_code(p, context, counters);
  if (p.size() == 4) return occupant_code(p, context);
  return std::nullopt;
}

std::string isomme_dummy_code(const std::string& model) {
  if (model.find("hybrid3") != std::string::npos && model.find("5th") != std::string::npos) return "HF";
  if (model.find("hybrid3") != std::string::npos) return "H3";
  return "00";
}

}  // namespace sim
