#pragma once
// ISO/TS 13499 channel codes for seatsim's channels, so that a run exported as ISO-MME
// (`seatsim export OUT --iso-mme DIR`) opens in the tools labs use and reads back with
// read_isomme_test. A code has 16 characters (docs/iso-mme-export.md lists every one we write):
//
//   1 1 HEAD 00 00 H3 AC X 0
//   | | |    |  |  |  |  | filter class: 0 = as solved, unfiltered (A 1000, B 600, C 180, D 60)
//   | | |    |  |  |  |  direction: X, Y, Z, R (resultant)
//   | | |    |  |  |  physical dimension: AC acceleration, FO force, MO moment
//   | | |    |  |  fine location 3: dummy type (H3 Hybrid III 50th male, HF Hybrid III 5th female,
//   | | |    |  |  00 none or not identified)
//   | | |    fine locations 1 and 2 (UP00 upper neck, LE00 / RI00 left / right femur, ...)
//   | | main location: HEAD, CHST, PELV, NECK, LUSP, FEMR, SEBE (belt), SEAT, SLED
//   | position: the occupant's place in the deck, 1 the first; 0 the sled and seat structure
//   test object: 1, the one sled of a run
#include <map>
#include <optional>
#include <string>

namespace sim {

// What a channel name alone does not say: each occupant's position digit and dummy code, and the
// occupant a belt restrains.
struct IsoMmeCodeContext {
  std::map<std::string, int> positions;         // occupant -> 1 ... 9
  std::map<std::string, std::string> dummies;   // occupant -> "H3", "HF", "00"
  std::map<std::string, std::string> belt_occupants;  // belt name -> occupant
};

struct IsoMmeChannelCode {
  std::string code;      // 16 characters
  std::string location;  // for the channel file's "Location" and the listing: "center head"
};

// The code of seatsim channel `name` ("center.head.accel.x", "belt.lap.lap.force",
// "sled.accel.x", "seat.reaction.n12.force.z"), or nullopt for a channel ISO/TS 13499 has no code
// for here (positions, contact forces, airbag gas, ...). Belt straps and seat legs are numbered
// in the order asked for (`counters` keeps the count), the first 00.
std::optional<IsoMmeChannelCode> isomme_code_for(const std::string& name, const IsoMmeCodeContext& context,
                                                 std::map<std::string, int>& counters);

// "H3" for a Hybrid III 50th male model, "HF" for a 5th female, else "00".
std::string isomme_dummy_code(const std::string& occupant_model);

}  // namespace sim
