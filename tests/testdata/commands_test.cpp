// Tests app/cmd_criteria.cpp (with its criteria_table.cpp) and app/cmd_correlate.cpp through CLI11 before app/main.cpp wires
// them: the two command files are compiled into this test (a local stand-in for main).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "app/cmd_correlate.cpp"  // NOLINT: compiled here on purpose
#include "app/cmd_criteria.cpp"   // NOLINT
#include "app/criteria_table.cpp"  // NOLINT
#include "app/guarded.cpp"        // NOLINT

namespace {

const std::string kDir = std::string(SEATSIM_TEST_DATA_DIR) + "/testdata/";

struct CommandRun {
  int exit_code = -1;
  std::string out, err;
};

CommandRun run(std::vector<std::string> args) {
  CLI::App root("seatsim");
  root.require_subcommand(1);
  app::GlobalOptions global;
  CommandRun r;
  app::add_criteria_command(root, global, r.exit_code);
  app::add_correlate_command(root, global, r.exit_code);
  std::vector<const char*> argv = {"seatsim"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  try {
    root.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    r.exit_code = root.exit(e);
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// A folder of scratch files, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("seatsim_cmd_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  std::filesystem::path dir_;
};

std::string channel_file(const std::string& code, const std::string& count, int samples) {
  std::string text = "Channel code :" + code + "\nUnit :g\nSampling interval :0.0001\nTime of first sample :0\n"
                     "Number of samples :" + count + "\n";
  for (int k = 0; k < samples; ++k) text += std::to_string(k % 7) + "\n";
  return text;
}

// A test container sled.mme + Channel/sled.chn + Channel/sled.001 with the given channel file.
std::string container(const ScratchDir& d, const std::string& chn, const std::string& channel) {
  d.write("Channel/sled.chn", chn);
  d.write("Channel/sled.001", channel);
  return d.write("sled.mme", "Data format edition number :1.6\nTest number :T1\n");
}

// What every failing run must look like: exit 2, a message naming the file, nothing half-printed
// on stdout that claims to be JSON.
void expect_bad_input(const CommandRun& r, const std::string& file, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find('{'), std::string::npos) << r.out;
}

// Regression: "Number of samples :1000000000" (or 999999999), or a channel list declaring 1e9
// channels, let std::bad_alloc escape and abort; text and --json, criteria and correlate.
TEST(Commands, HugeDeclaredCountsExitTwoNamingFileLineAndKey) {
  const ScratchDir d("counts");
  for (const std::string count : {"1000000000", "999999999"}) {
    const std::string chan = d.write("huge.001", channel_file("11HEAD0000H3ACXA", count, 3));
    for (const bool json : {false, true}) {
      std::vector<std::string> criteria = {"criteria", chan}, correlate = {"correlate", chan, chan};
      if (json) criteria.push_back("--json"), correlate.push_back("--json");
      expect_bad_input(run(criteria), chan + ":5: Number of samples", "declares " + count + " samples");
      expect_bad_input(run(correlate), chan + ":5: Number of samples", "declares " + count + " samples");
    }
  }
  const std::string mme = container(d, "Number of channels :1000000000\nName of channel 001 :11HEAD0000H3ACXA\n",
                                    channel_file("11HEAD0000H3ACXA", "20", 20));
  for (const bool json : {false, true}) {
    std::vector<std::string> args = {"criteria", mme};
    if (json) args.push_back("--json");
    expect_bad_input(run(args), "sled.chn:1: Number of channels", "from 0 to 999");
  }
}

// Regression: invalid UTF-8 in a channel code with --json threw nlohmann type_error 316 (abort).
TEST(Commands, InvalidUtf8InATestFileExitsTwoWithByteOffset) {
  const ScratchDir d("utf8");
  const std::string chan = d.write("bad.001", channel_file("11HEAD\xFF\xFE\xFD", "20", 20));
  for (const bool json : {false, true}) {
    std::vector<std::string> criteria = {"criteria", chan}, correlate = {"correlate", chan, chan};
    if (json) criteria.push_back("--json"), correlate.push_back("--json");
    expect_bad_input(run(criteria), chan + ":1:21", "invalid UTF-8: byte 0xFF at byte offset 20");
    expect_bad_input(run(correlate), chan + ":1:21", "invalid UTF-8: byte 0xFF at byte offset 20");
  }
  const std::string csv = d.write("bad.csv", std::string("time [s], a [g]\n0, 1\n0.1, 2\0\n", 29));
  expect_bad_input(run({"correlate", csv, csv, "--json"}), csv + ":3:7", "NUL byte at byte offset 27");
}

// Regression: a reference around 1e308 crashed seatsim correlate (SIGSEGV).
TEST(Commands, HugeValuesExitTwoNamingFileLineAndColumn) {
  const ScratchDir d("huge");
  std::string ref = "time [s], a [g]\n", cmp = ref;
  for (int k = 0; k < 100; ++k) {
    const std::string t = std::to_string(k * 1e-3);
    ref += t + ", " + (k == 40 ? "1.7e308" : std::to_string(k % 9)) + "\n";
    cmp += t + ", " + std::to_string(k % 8) + "\n";
  }
  const std::string r = d.write("ref.csv", ref), c = d.write("cmp.csv", cmp);
  expect_bad_input(run({"correlate", r, c}), r + ":42:2: a", "beyond the magnitude limit");
  expect_bad_input(run({"correlate", c, r, "--json"}), r + ":42:2: a", "beyond the magnitude limit");
  expect_bad_input(run({"criteria", r, "--json"}), r + ":42:2: a", "beyond the magnitude limit");
}

// A pair that cannot be rated (the reference is zero everywhere; the curves share no time) is
// "not rated" with the reason, and null with the reason in --json: never NaN. Exit 0.
TEST(Commands, UnratablePairsSayNotRatedNeverNaN) {
  const ScratchDir d("unrated");
  std::string zero = "time [s], a [g]\n", flat = zero, late = zero, pulse = zero;
  for (int k = 0; k < 100; ++k) {
    const std::string t = std::to_string(k * 1e-3);
    zero += t + ", 0\n";
    flat += t + ", 3\n";
    pulse += t + ", " + std::to_string(k < 50 ? k : 100 - k) + "\n";
    late += std::to_string(1.0 + k * 1e-3) + ", 3\n";
  }
  const std::string z = d.write("zero.csv", zero), f = d.write("flat.csv", flat), l = d.write("late.csv", late),
                    p = d.write("pulse.csv", pulse);
  const CommandRun text = run({"correlate", z, p});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("not rated: the reference curve is zero everywhere"), std::string::npos) << text.out;
  const CommandRun apart = run({"correlate", f, l, "--json"});
  ASSERT_EQ(apart.exit_code, 0) << apart.err;
  const nlohmann::json j = nlohmann::json::parse(apart.out);
  EXPECT_TRUE(j[0]["overall"].is_null()) << apart.out;
  EXPECT_TRUE(j[0]["grade"].is_null()) << apart.out;
  EXPECT_NE(j[0]["not_rated"].get<std::string>().find("fewer than 10"), std::string::npos) << apart.out;
  for (const auto& args : std::vector<std::vector<std::string>>{{"correlate", f, f}, {"correlate", f, p},
                                                                {"correlate", f, f, "--json"}, {"correlate", z, p, "--json"}}) {
    const CommandRun r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  }
}

TEST(CriteriaCommand, PrintsTableWithVerdicts) {
  const CommandRun r = run({"criteria", kDir + "sled/sled.mme", "--regulation", "14cfr25.562"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lumbar_load"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;  // 7.5 kN > 1,500 lb
  EXPECT_NE(r.out.find("hic15"), std::string::npos);
  const CommandRun f = run({"criteria", kDir + "sled/sled.mme", "--regulation", "25.562", "--fail-on-criteria"});
  EXPECT_EQ(f.exit_code, 1);
}

// The table prints what the report prints (issue 18 item 7): g, kN or lbf, times in ms, and the
// occupant of an ISO-MME code named as one.
TEST(CriteriaCommand, PrintsTheReportsDisplayUnitsAndNamesTheOccupant) {
  const CommandRun si = run({"criteria", kDir + "sled/sled.mme", "--regulation", "14cfr25.562"});
  ASSERT_EQ(si.exit_code, 0) << si.err;
  EXPECT_NE(si.out.find("at [ms]"), std::string::npos) << si.out;
  EXPECT_NE(si.out.find("11 (test object 1, position 1)"), std::string::npos) << si.out;
  const auto row = [](const std::string& out, const std::string& id) {
    const size_t at = out.find("  " + id + " ");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  // A 7.5 kN lumbar peak at 30 ms against 1,500 lbf; the head's 50 g peak at 20 ms.
  const auto has = [](const std::string& text, const char* pattern) { return std::regex_search(text, std::regex(pattern)); };
  EXPECT_TRUE(has(row(si.out, "lumbar_load"), R"(7\.500\s+kN\s+6\.672 .* 30\.00 )")) << row(si.out, "lumbar_load");
  EXPECT_TRUE(has(row(si.out, "head_peak"), R"(50\.00\s+g .* 20\.00 )")) << row(si.out, "head_peak");
  EXPECT_EQ(row(si.out, "hic").find(" 1 "), std::string::npos) << "a dimensionless unit shows as '-': " << row(si.out, "hic");
  const CommandRun english = run({"criteria", kDir + "sled/sled.mme", "--regulation", "14cfr25.562", "--units", "english"});
  ASSERT_EQ(english.exit_code, 0) << english.err;
  EXPECT_TRUE(has(row(english.out, "lumbar_load"), R"(1686\s+lbf\s+1500 )")) << row(english.out, "lumbar_load");
}

// The real ISO-MME channel of the reference data (an upper-neck Mz alone): no criterion, but the
// table says what it read and what it took each channel for.
TEST(CriteriaCommand, AFileThatYieldsNoCriterionListsWhatItRead) {
  const CommandRun r = run({"criteria", kDir + "test.001"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("read 1 channel(s):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("24NECKUP00P2MOZP  Neck Upper Moment Z, IDN P1.5  N*m, 6000 samples  -> upper_neck moment z of 24"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no criterion can be computed from them"), std::string::npos) << r.out;
}

// An ISO-MME test folder is read as its .mme with Channel/, and the table lists every channel read.
TEST(CriteriaCommand, ReadsAWholeIsoMmeTestFolderAndListsWhatItRead) {
  const CommandRun r = run({"criteria", kDir + "sled", "--regulation", "14cfr25.562"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sled.mme"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(read [0-9]+ channel\(s\):)"))) << r.out;
  EXPECT_NE(r.out.find("-> lumbar force z of 11"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lumbar_load"), std::string::npos) << r.out;
  const ScratchDir empty("no_mme");
  empty.write("readme.txt", "no test here\n");
  expect_bad_input(run({"criteria", (std::filesystem::path(empty.write("readme.txt", "x")).parent_path()).string()}),
                   "no_mme", "must hold an ISO-MME test (<test>.mme with Channel/), found no .mme");
}

TEST(CriteriaCommand, JsonOutput) {
  const CommandRun r = run({"criteria", kDir + "sled/sled.mme", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["regulation"], "none");
  bool lumbar = false;
  for (const auto& c : j["criteria"])
    if (c["id"] == "lumbar_load") {
      lumbar = true;
      EXPECT_NEAR(c["value"].get<double>(), 7500.0, 10.0);  // CFC 600 of a 40 ms half-sine: < 0.1 % change
    }
  EXPECT_TRUE(lumbar);
}

TEST(CriteriaCommand, BadInputExitsTwoWithMessage) {
  const CommandRun r = run({"criteria", kDir + "missing.mme"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.mme"), std::string::npos) << r.err;
  const CommandRun g = run({"criteria", kDir + "sled/sled.mme", "--regulation", "part99"});
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.err.find("unknown regulation"), std::string::npos);
}

// A lab file with its time in ms and no unit: exit 2, the message names the column and asks for the unit.
TEST(CriteriaCommand, ATimeColumnWithoutUnitAtAnImplausibleRateExitsTwoNamingIt) {
  const ScratchDir d("no_time_unit");
  const std::string csv = d.write("lab.csv", "Zeit;11HEAD0000H3ACXA [g]\n0;1,5\n0,1;2\n0,2;2,5\n");
  expect_bad_input(run({"criteria", csv}), csv + ":1:1: Zeit: the time column has no unit", "give its unit, 'name [ms]'");
  // --decimal point refuses the decimal commas instead of guessing.
  expect_bad_input(run({"criteria", csv, "--decimal", "point"}), csv + ":2:2", "'1,5' is not a number (read with a decimal point)");
}

TEST(CorrelateCommand, RatesCurvePair) {
  const CommandRun same = run({"correlate", kDir + "iso18571_reference.csv", kDir + "iso18571_reference.csv", "--json"});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  const nlohmann::json j = nlohmann::json::parse(same.out);
  EXPECT_DOUBLE_EQ(j[0]["overall"].get<double>(), 1.0);
  const CommandRun pair = run({"correlate", kDir + "iso18571_reference.csv", kDir + "iso18571_comparison.csv"});
  EXPECT_EQ(pair.exit_code, 0) << pair.err;
  EXPECT_NE(pair.out.find("R    overall"), std::string::npos) << pair.out;
  const CommandRun bad = run({"correlate", kDir + "iso18571_reference.csv", kDir + "sled/sled.mme", "--channel", "nope"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no signal 'nope'"), std::string::npos) << bad.err;
}

}  // namespace
