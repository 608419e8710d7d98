// Tests sim/study/responses.cpp on a hand-written summary.json: criteria by id (of a named
// occupant or the first that has it), verdicts, JSON pointers, and null with a reason for what the
// outputs do not hold; channel reductions.
#include "sim/study/responses.h"

#include <gtest/gtest.h>

#include "tests/app/cli_runner.h"

namespace sim::study {
namespace {

Response response(Response::Source source, std::string what, std::string field = "value", std::string occupant = "") {
  Response r;
  r.name = what;
  r.source = source;
  r.what = std::move(what);
  r.field = std::move(field);
  r.occupant = std::move(occupant);
  return r;
}

TEST(Responses, ReadCriteriaVerdictsAndPointersFromSummaryJson) {
  const std::filesystem::path dir = cli_test::fresh_dir("responses");
  cli_test::write_text(dir / "summary.json", R"({
    "run": {"steps": 200},
    "verdicts": [{"id": "lumbar", "value": 6100.5, "pass": true}],
    "occupants": [{"name": "left", "criteria": [{"id": "hic15", "value": 310, "margin": 0.69}]},
                  {"name": "right", "criteria": [{"id": "hic15", "value": 420, "margin": 0.58}]}]})");
  using S = Response::Source;
  const PointResponses r = read_responses(dir, {response(S::Criterion, "hic15"), response(S::Criterion, "hic15", "margin", "right"),
                                                response(S::Verdict, "lumbar", "pass"), response(S::Summary, "/run/steps"),
                                                response(S::Criterion, "nij"), response(S::Summary, "/run/nothing")});
  ASSERT_EQ(r.values.size(), 6u);
  EXPECT_EQ(r.values[0], 310);
  EXPECT_EQ(r.values[1], 0.58);
  EXPECT_EQ(r.values[2], true);
  EXPECT_EQ(r.values[3], 200);
  EXPECT_TRUE(r.values[4].is_null());
  EXPECT_TRUE(r.values[5].is_null());
  ASSERT_EQ(r.missing.size(), 2u);
  EXPECT_EQ(r.missing[0], "nij: summary.json has no criterion 'nij'");
  EXPECT_EQ(r.missing[1], "/run/nothing: summary.json has no /run/nothing");
}

TEST(Responses, ChannelReductions) {
  const std::vector<double> v = {0.0, 2.0, -3.0, 1.0};
  EXPECT_EQ(reduce_channel(v, "max"), 2.0);
  EXPECT_EQ(reduce_channel(v, "min"), -3.0);
  EXPECT_EQ(reduce_channel(v, "peak"), -3.0);
  EXPECT_EQ(reduce_channel(v, "final"), 1.0);
}

}  // namespace
}  // namespace sim::study
