// Tests the seatsim executable against input from strangers: every case the robustness pass
// found (decks that crashed, hung or were accepted though invalid, names that became paths,
// output folders that could not be written) ends in exit 2 with a located message, within a few
// seconds, and writes nothing. Covers sim/deck (loader, yaml_structure), sim/core (input_file,
// file_name, atomic_file) and app/output_folder.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <regex>

#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cli_test::fresh_dir;
using cli_test::read_text;
using cli_test::write_text;

const fs::path kDeckData = fs::path(SEATSIM_TEST_DATA_DIR) / "deck";

// A folder holding the deck loader's base case (and its occupant file), with `edit` applied to
// the deck text: each (from, to) replaces the first `from`.
fs::path deck_with(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  const fs::path dir = fresh_dir(name);
  fs::copy_file(kDeckData / "two_link.yaml", dir / "two_link.yaml");
  std::string text = read_text(kDeckData / "base.yaml");
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the base deck has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  write_text(dir / "deck.yaml", text);
  return dir;
}

// `seatsim check` and `seatsim run` both refuse the deck with exit 2 and a message matching
// `pattern`, quickly, and run writes nothing: its OUT is not even created.
// `hang_limit` (s) tells a hang from a slow refusal; it is not a speed requirement.
void expect_refused(const fs::path& dir, const std::string& pattern, double hang_limit = 20.0) {
  SCOPED_TRACE(dir.string());
  const cli_test::Result check = cli_test::run({"check", (dir / "deck.yaml").string()}, hang_limit);
  EXPECT_FALSE(check.timed_out) << "check hung";
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_TRUE(std::regex_search(check.err, std::regex(pattern))) << "check said: " << check.err;
  const fs::path out = dir / "out";
  const cli_test::Result run = cli_test::run({"run", (dir / "deck.yaml").string(), "-o", out.string(), "-q"}, hang_limit);
  EXPECT_FALSE(run.timed_out) << "run hung";
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(std::regex_search(run.err, std::regex(pattern))) << "run said: " << run.err;
  EXPECT_FALSE(fs::exists(out)) << "run wrote into OUT though the deck was refused";
}

// ---------------------------------------------------------------------------------------------
// Requirements (criteria.requirements): one the occupant's channels cannot give is refused at
// its key, whether it names a criterion or another rule's paragraph; a rule's own paragraph the
// deck did not touch is "not assessed" instead (tests/criteria/judge_requirements_test.cpp).

TEST(BadDecks, ARequirementWhoseChannelRoleTheOccupantLacks) {
  const std::string rule = "criteria:\n  regulation: far25.562";
  expect_refused(deck_with("requirement_role", {{rule, rule + "\n  requirements:\n    - {criterion: neck_flexion, "
                                                              "limit: 1700 lbf*in, source: SOM-TA 4.4.2.3}"}}),
                 R"(deck\.yaml:52:19: criteria\.requirements\[0\]\.criterion: expected a requirement the occupants' )"
                 R"(channels can give: occupant 'center' \(two-link-test\) has no upper neck load cell moment channel for )"
                 R"(neck_flexion, found 'neck_flexion')");
  expect_refused(deck_with("requirement_role_paragraph", {{rule, rule + "\n  requirements:\n    - {rule: somta, "
                                                                        "paragraph: neck-extension}"}}),
                 R"(deck\.yaml:52:32: criteria\.requirements\[0\]\.paragraph: expected a requirement .* for )"
                 R"(neck_extension, found 'neck-extension')");
}

// ---------------------------------------------------------------------------------------------
// YAML strictness

TEST(BadDecks, DuplicateKeyInAFreeNamedMapping) {
  expect_refused(deck_with("dupjoint", {{"joints: {neck: 5 deg}", "joints: {neck: 5 deg, neck: 7 deg}"}}),
                 R"(deck\.yaml:9:\d+: occupants\[0\]\.position\.joints\.neck: duplicate key 'neck' \(first at line 9\))");
}

TEST(BadDecks, TwoDocumentsInOneFile) {
  const fs::path dir = deck_with("twodocs", {});
  write_text(dir / "deck.yaml", read_text(dir / "deck.yaml") + "---\ntitle: second\n");
  expect_refused(dir, R"(deck\.yaml:\d+:\d+: a second YAML document in one file)");
}

TEST(BadDecks, SelfReferencingAlias) {
  expect_refused(deck_with("alias", {{"criteria:", "junk: &a [*a]\ncriteria:"}}),
                 R"(deck\.yaml:\d+:\d+: junk\[0\]: an alias inside the collection it names)");
}

TEST(BadDecks, AliasesThatExpandToBillionsOfNodes) {
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 8; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  expect_refused(deck_with("bomb", {{"criteria:", bomb + "criteria:"}}), R"(more than 2000000 YAML nodes)");
}

TEST(BadDecks, NulByteWithItsOffset) {
  const fs::path dir = deck_with("nul", {});
  std::string text = read_text(dir / "deck.yaml");
  const size_t at = text.find("Deck loader");
  text[at] = '\0';
  write_text(dir / "deck.yaml", text);
  expect_refused(dir, "deck\\.yaml:1:8: byte offset " + std::to_string(at) + ": a NUL byte");
}

TEST(BadDecks, InvalidUtf8WithItsOffset) {
  const fs::path dir = deck_with("utf8", {{"Deck loader", "Deck \xFF\xFE\xFD loader"}});
  expect_refused(dir, R"(deck\.yaml:1:13: byte offset 12: invalid UTF-8 \(byte 0xFF\))");
}

TEST(BadDecks, IncludeOfAnEmptyName) {
  expect_refused(deck_with("incempty", {{"model: two_link.yaml", "model: !include \"\""}}),
                 R"(occupants\[0\]\.model: expected a file name, found an empty one)");
}

TEST(BadDecks, IncludeOfAFolder) {
  const fs::path dir = deck_with("incdir", {{"model: two_link.yaml", "model: !include sub"}});
  fs::create_directories(dir / "sub");
  expect_refused(dir, R"(occupants\[0\]\.model: cannot read 'sub': it is a folder, expected a regular file)");
}

TEST(BadDecks, IncludeOfAnEmptyOrBlankFile) {
  const fs::path dir = deck_with("incblank", {{"pulse:", "environment: !include blank.yaml\npulse:"}});
  write_text(dir / "blank.yaml", "  \n# only a comment\n\n");
  expect_refused(dir, R"(environment: '.*blank\.yaml' is empty)");
}

TEST(BadDecks, IncludeOfAFifoDoesNotBlock) {
  const fs::path dir = deck_with("fifo", {{"pulse:", "environment: !include pipe.yaml\npulse:"}});
  ASSERT_EQ(::mkfifo((dir / "pipe.yaml").c_str(), 0600), 0);
  expect_refused(dir, R"(environment: cannot read 'pipe\.yaml': it is a FIFO \(named pipe\))");
}

TEST(BadDecks, IncludeOfADevice) {
  for (const char* device : {"/dev/urandom", "/dev/zero"}) {
    expect_refused(deck_with("dev", {{"pulse:", std::string("environment: !include ") + device + "\npulse:"}}),
                   R"(cannot read '/dev/.*': it is a character device, expected a regular file)");
  }
}

TEST(BadDecks, OccupantFileThatIsADevice) {
  expect_refused(deck_with("devmodel2", {{"model: two_link.yaml", "model: !include /dev/urandom"}}),
                 R"(it is a character device)");
}

TEST(BadTestFiles, AFifoOrADeviceIsRefusedWithoutBlocking) {
  const fs::path dir = fresh_dir("testfifo");
  ASSERT_EQ(::mkfifo((dir / "test.csv").c_str(), 0600), 0);
  for (const std::string& file : {(dir / "test.csv").string(), std::string("/dev/zero")}) {
    for (const char* command : {"criteria", "correlate"}) {
      std::vector<std::string> args = {command, file};
      if (std::string(command) == "correlate") args.push_back(file);
      const cli_test::Result r = cli_test::run(args, 20.0);
      EXPECT_FALSE(r.timed_out) << command << " " << file << " hung";
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find("expected a regular file"), std::string::npos) << r.err;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Limits checked before any work

TEST(BadDecks, AHundredThousandViews) {
  std::string views = "  views:\n";
  for (int i = 0; i < 100000; ++i) views += "    - {name: v" + std::to_string(i) + "}\n";
  // Parsing the 100,000-entry YAML takes 2-3 s in Release and several times that under the
  // sanitizers on a loaded machine (it passed the 20 s guard alone but not always beside a build).
  expect_refused(deck_with("views", {{"  views:\n    - {name: side, preset: left}\n", views}}),
                 R"(output\.views\[32\]: expected at most 32 views, found 100000)", 120.0);
}

TEST(BadDecks, AChannelIntervalThatWouldNeverEnd) {
  expect_refused(deck_with("interval", {{"print_interval: 0.01", "print_interval: 0.01\n  channel_interval: 1e-12"}}),
                 R"(output\.channel_interval: 2e\+11 samples a channel over t_end = 0\.2 s, more than the 2000000)");
}

TEST(BadDecks, BillionsOfSteps) {
  expect_refused(deck_with("tend", {{"t_end: 0.2", "t_end: 1e9"}}), R"(solver\.(dt|t_end)?.*1e\+13 steps)");
}

TEST(BadDecks, TitleAndDescriptionTooLong) {
  expect_refused(deck_with("title", {{"title: Deck loader base case", "title: " + std::string(100000, 'x')}}),
                 R"(title: expected at most 10000 characters, found 100000)");
  expect_refused(deck_with("descr", {{"description: A valid deck", "description: " + std::string(10000000, 'y')}}),
                 R"(description: expected at most 100000 characters, found 10000)");
}

TEST(BadDecks, ViewFieldOfViewOutOfRange) {
  expect_refused(deck_with("fov", {{"{name: side, preset: left}", "{name: side, preset: left, projection: perspective, fov: 1e9}"}}),
                 R"(output\.views\[0\]\.fov: expected an angle in \[1 deg, 170 deg\])");
}

TEST(BadDecks, HugeCoordinate) {
  expect_refused(deck_with("huge", {{"pelvis: [0.1, 0, 0.35]", "pelvis: [1e308, 0, 0.35]"}}),
                 R"(occupants\[0\]\.position\.pelvis.*magnitude at most 10000 m)");
}

TEST(BadDecks, UnitExponentThatOverflows) {
  expect_refused(deck_with("exponent", {{"slack: 5 mm", "slack: 5 m^99999999999"}}), R"(belts\[0\]\.webbing\.slack: bad exponent)");
}

// ---------------------------------------------------------------------------------------------
// Names that become file names (issue: output-folder safety)

TEST(BadDecks, NamesThatWouldLeaveTheOutputFolder) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"- name: center", "- name: \"../../../../tmp/seatsim-escape/evil\""},
      {"- name: center", "- name: \"a/b\""},
      {"- name: center", "- name: \"bad\\0name\""},
      {"- name: center", "- name: \"two\\nlines\""},
      {"- name: center", "- name: " + std::string(4096, 'o')},
      {"- name: lap", "- name: \"../lap\""},
      {"- bodies: [center.pelvis]", "- name: \"x/../../y\"\n    bodies: [center.pelvis]"},
      {"{name: side, preset: left}", "{name: \"../side\", preset: left}"},
      {"{name: side, preset: left}", "{name: " + std::string(256, 'v') + ", preset: left}"},
  };
  for (const auto& [from, to] : cases) {
    expect_refused(deck_with("names", {{from, to}}), R"(\.name: expected a name of at most 64 letters)");
    EXPECT_FALSE(fs::exists("/tmp/seatsim-escape"));
  }
}

// ---------------------------------------------------------------------------------------------
// Decks from others: --confine

TEST(Confine, RefusesAbsolutePathsFilesOutsideAndLinksOut) {
  const fs::path dir = deck_with("confine", {{"model: two_link.yaml", "model: sub/two_link.yaml"}});
  fs::create_directories(dir / "sub");
  fs::copy_file(dir / "two_link.yaml", dir / "sub" / "two_link.yaml");
  const std::string deck = (dir / "deck.yaml").string();
  EXPECT_EQ(cli_test::run({"check", deck, "--confine"}).exit_code, 0) << "a file inside the deck's tree is fine";

  write_text(dir / "abs.yaml", read_text(deck).replace(read_text(deck).find("sub/two_link.yaml"), 17, (dir / "two_link.yaml").string()));
  cli_test::Result r = cli_test::run({"check", (dir / "abs.yaml").string(), "--confine"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absolute paths are not allowed in a confined deck"), std::string::npos) << r.err;

  const fs::path inner = dir / "sub" / "deck.yaml";
  write_text(inner, read_text(deck).replace(read_text(deck).find("sub/two_link.yaml"), 17, "../two_link.yaml"));
  r = cli_test::run({"check", inner.string(), "--confine"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("outside the folders a confined deck may read"), std::string::npos) << r.err;
  EXPECT_EQ(cli_test::run({"check", inner.string(), "--confine", "--allow", dir.string()}).exit_code, 0);

  fs::remove(dir / "sub" / "two_link.yaml");
  fs::create_symlink(dir / "two_link.yaml", dir / "sub" / "two_link.yaml");
  const fs::path linked = dir / "sub" / "linked.yaml";
  write_text(linked, read_text(deck).replace(read_text(deck).find("sub/two_link.yaml"), 17, "two_link.yaml"));
  r = cli_test::run({"check", linked.string(), "--confine"});
  EXPECT_EQ(r.exit_code, 2) << "a link out of the tree";
  EXPECT_NE(r.err.find("resolves to"), std::string::npos) << r.err;
  EXPECT_EQ(cli_test::run({"check", linked.string()}).exit_code, 0) << "unconfined, the link is followed";
}

TEST(Confine, TheDeckCanConfineItself) {
  const fs::path dir = deck_with("selfconfine", {{"units: SI", "units: SI\nconfine: true"}, {"model: two_link.yaml", "model: /etc/passwd.yaml"}});
  const cli_test::Result r = cli_test::run({"check", (dir / "deck.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("occupants[0].model: cannot read '/etc/passwd.yaml': absolute paths are not allowed"), std::string::npos) << r.err;
}

}  // namespace
