#pragma once
// Numbers in the text of run facts ("14.96 m/s", "yaw 0 deg"): significant digits as printf's %g
// gives them, the same text on every run. The report reads "number unit" facts back and shows
// them in the deck's units.
#include <sstream>
#include <string>

namespace sim {

inline std::string number_text(double v, int significant = 4) {
  std::ostringstream s;
  s.precision(significant);
  s << v;
  return s.str();
}

}  // namespace sim
