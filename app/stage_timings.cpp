#include "app/stage_timings.h"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace app {

void StageTimings::add(const std::string& name, double seconds) {
  const auto it = std::find_if(stages_.begin(), stages_.end(), [&](const auto& s) { return s.first == name; });
  if (it == stages_.end()) stages_.emplace_back(name, seconds);
  else it->second += seconds;
}

void StageTimings::print(std::ostream& out) const {
  const auto line = [&](const std::string& name, double seconds) {
    char text[96];
    std::snprintf(text, sizeof text, "  %-24s %9.3f s\n", name.c_str(), seconds);
    out << text;
  };
  out << "seatsim: timings (wall, steady clock):\n";
  for (const auto& [name, seconds] : stages_) line(name, seconds);
  line("total", seconds_since(start_));
}

}  // namespace app
