#pragma once
// `seatsim run --timings`: the wall time of each stage of a run on std::chrono::steady_clock,
// printed to stderr with the other progress lines when the run ends. Never written into the
// output folder, so the outputs are the same bytes with the option as without it.
#include <chrono>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/seconds_since.h"

namespace app {

using sim::seconds_since;

class StageTimings {
 public:
  // Adds seconds to stage `name`; stages are listed in the order first added.
  void add(const std::string& name, double seconds);

  // f(), its wall time added to stage `name`.
  template <class F>
  decltype(auto) time(const std::string& name, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    struct AddOnExit {  // also when f throws: the stage took that long before it failed
      StageTimings& t;
      const std::string& name;
      std::chrono::steady_clock::time_point start;
      ~AddOnExit() { t.add(name, seconds_since(start)); }
    } add_on_exit{*this, name, start};
    return f();
  }

  // "seatsim: timings (wall, steady clock):" then one line a stage and the total since this
  // object was made.
  void print(std::ostream& out) const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace app
