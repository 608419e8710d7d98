#pragma once
// Bad airbag input, the general bag's and the Wayne State bag's alike: a good deck with one text
// replaced per case, each checked to exit 2 with the file, a line and the key in its message.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../solver/solver_test_util.h"

namespace airbag_test {

struct BadBag {
  const char* name;
  std::string deck;
  const char* key;  // what the message must name
};

// `good` with its one occurrence of `from` replaced by `to` (a failure when `from` is absent).
inline std::string replaced(const std::string& good, const std::string& from, const std::string& to) {
  const size_t at = good.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string d = good;
  return at == std::string::npos ? d : d.replace(at, from.size(), to);
}

// `seatsim check` on each case: exit 2, its key and "deck.yaml:" (file and line) in the message.
inline void expect_each_refused(const std::vector<BadBag>& cases, const std::string& folder_prefix) {
  for (const BadBag& c : cases) {
    const auto dir = solver_test::fresh_dir(folder_prefix + c.name);
    const auto file = solver_test::write_text(dir / "deck.yaml", c.deck);
    const solver_test::ExeResult r = solver_test::run_seatsim("check \"" + file.string() + "\"", dir / "log.txt");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("deck.yaml:"), std::string::npos) << c.name << ": " << r.output;  // file and line
  }
}

}  // namespace airbag_test
