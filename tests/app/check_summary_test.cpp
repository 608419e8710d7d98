// `seatsim check` lists what a deck inflates and ties (app/model_summary.cpp): each gas bag with
// its mount and trigger, each Wayne State bag with its variant and R0, each discrete spring with
// its ends; a bag disabled by --set says it is left out.
#include <gtest/gtest.h>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::run;

std::string check_of(const std::string& sample, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"check", (fs::path(SEATSIM_SOURCE_DIR) / "samples" / sample / "deck.yaml").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const cli_test::Result r = run(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST(CheckSummary, ListsTheBeltBagAndSaysWhenItIsLeftOut) {
  EXPECT_NE(check_of("bulkhead-airbag-belt").find("airbags: 1\n  lap_bag (ellipsoid, on belt:lap, 7 ellipsoid(s), fires at "),
            std::string::npos);
  EXPECT_NE(check_of("bulkhead-airbag-belt", {"--set", "airbags.0.enabled=false"}).find(", disabled: left out of the run)"),
            std::string::npos);
}

TEST(CheckSummary, ListsTheWayneStateBag) {
  EXPECT_NE(check_of("hsri-driver-airbag").find("airbags: 1\n  driver_bag (Wayne State driver bag, R0 0.14 m, 2 ellipsoid(s))"),
            std::string::npos);
}

}  // namespace
