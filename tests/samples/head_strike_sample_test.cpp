// samples/far25-562-test2-head-strike (docs/seat-in-front.md): the passenger's head strikes the
// seat back in front, whose break-over holds its moment; the report has the head-path figure, and
// summary.json the 25.562(c) verdicts with the HIC over the head contact.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fe_run_util.h"

namespace {

namespace fs = std::filesystem;
using namespace fe_samples;

TEST(HeadStrikeSample, StrikesTheSeatInFrontAndReportsTheHeadPathAndVerdicts) {
  const fs::path out = fs::temp_directory_path() / ("seatsim_head_strike_" + std::to_string(getpid()));
  fs::remove_all(out);
  const CommandResult r =
      run_seatsim("--quiet run " + quoted(sample_deck("far25-562-test2-head-strike")) + " -o " + quoted(out.string()) + " --no-frames");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;  // 1: a requirement failed
  EXPECT_TRUE(fs::exists(out / "report_assets" / "head_path_passenger.svg"));
  std::ifstream html_in(out / "report.html");
  const std::string html{std::istreambuf_iterator<char>(html_in), std::istreambuf_iterator<char>()};
  EXPECT_NE(html.find("Head path and the seat in front"), std::string::npos);

  std::ifstream summary_in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary_in);
  // The head's first contact is with the seat in front.
  std::optional<double> head_hit;
  for (const auto& i : s["impacts"])
    if (i["contact"].get<std::string>().find(":passenger.head/front1_") != std::string::npos && !head_hit)
      head_hit = i["time_s"].get<double>();
  ASSERT_TRUE(head_hit);
  // Every paragraph of 25.562(c) on the occupant has its verdict; (c)(5) is the HIC over the contact,
  // which opens at the predicted first head contact.
  std::set<std::string> ids;
  for (const auto& v : s["verdicts"]) ids.insert(v["id"].get<std::string>());
  for (const char* id : {"passenger.25.562(c)(2)", "passenger.25.562(c)(4)", "passenger.25.562(c)(5)",
                         "passenger.25.562(c)(6)-left", "passenger.25.562(c)(6)-right", "25.562(c)(7)", "25.562(c)(8)"})
    EXPECT_TRUE(ids.count(id)) << id;
  bool found = false;
  for (const auto& o : s["occupants"])
    for (const auto& c : o["criteria"])
      if (c["id"] == "hic") {
        found = true;
        EXPECT_EQ(c["name"].get<std::string>().rfind("HIC over the head contact", 0), 0u) << c["name"];
        EXPECT_LE(c["t_start_s"].get<double>(), *head_hit);
        EXPECT_GT(c["t_start_s"].get<double>(), *head_hit - 2e-4);  // the sample before the hit (0.1 ms channels)
        EXPECT_EQ(c["regulation"], "14 CFR 25.562(c)(5)");
      }
  EXPECT_TRUE(found);
  fs::remove_all(out);
}

}  // namespace
