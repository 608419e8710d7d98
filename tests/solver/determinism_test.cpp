// Determinism: the same deck run twice through `seatsim run`, and with one or two render
// threads, writes byte-identical products; summary.json differs only in its wall time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cushion_case.h"

namespace {

using namespace solver_test;

// Every regular file below dir, as paths relative to it, sorted.
std::vector<fs::path> files_below(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir));
  std::sort(out.begin(), out.end());
  return out;
}

// Runs the cushion case (frames, animation, report) once per entry of `runs` (name, options)
// into root/<name>; returns false (with a failure) when a run does not exit 0.
bool run_all(const fs::path& root, const std::vector<std::pair<std::string, std::string>>& runs) {
  CushionCase c;
  c.outputs = true;
  c.lateral = true;
  const fs::path deck = write_text(root / "case.yaml", cushion_deck(c));
  bool ok = true;
  for (const auto& [name, options] : runs) {
    const ExeResult r = run_seatsim("run \"" + deck.string() + "\" -o \"" + (root / name).string() + "\" " + options,
                                    root / (name + ".log"));
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    ok = ok && r.exit_code == 0;
  }
  return ok;
}

// The same files in x and y, byte-identical where `compare(file)` says so; returns how many.
template <class Compare>
int expect_same(const fs::path& x, const fs::path& y, Compare compare) {
  const std::vector<fs::path> fx = files_below(x), fy = files_below(y);
  EXPECT_EQ(fx, fy) << x << " against " << y;
  int compared = 0;
  for (const fs::path& f : fx) {
    if (!compare(f) || !fs::exists(y / f)) continue;
    ++compared;
    EXPECT_TRUE(read_text(x / f) == read_text(y / f)) << f << " differs between " << x << " and " << y;
  }
  return compared;
}

// What the issue lists as data products (the report is compared separately).
bool is_data_product(const fs::path& f) {
  const std::string top = f.begin()->string();
  return top == "channels" || top == "frames" || f == "recording.json" || f == "animation.glb" || f == "junit.xml";
}

TEST(Determinism, RepeatedRunsAndThreadCountsWriteTheSameBytes) {
  const fs::path root = fresh_dir("determinism");
  ASSERT_TRUE(run_all(root, {{"a", "--threads 2"}, {"b", "--threads 2"}, {"t1", "--threads 1"}}));
  // Every product is there.
  for (const char* f : {"recording.json", "animation.glb", "report.html", "report.pdf", "junit.xml", "summary.json"})
    EXPECT_TRUE(fs::exists(root / "a" / f)) << f;
  EXPECT_FALSE(files_below(root / "a" / "channels").empty());
  EXPECT_FALSE(files_below(root / "a" / "frames").empty());
  for (const char* other : {"b", "t1"}) {
    EXPECT_GE(expect_same(root / "a", root / other, is_data_product), 10);
    // summary.json: the same but for the wall time.
    nlohmann::json x = nlohmann::json::parse(read_text(root / "a" / "summary.json"));
    nlohmann::json y = nlohmann::json::parse(read_text(root / other / "summary.json"));
    ASSERT_TRUE(x.contains("wall_time_s"));
    x.erase("wall_time_s");
    y.erase("wall_time_s");
    EXPECT_EQ(x, y) << "summary.json, a against " << other;
  }
}

TEST(Determinism, ReportIsByteIdentical) {
  const fs::path root = fresh_dir("determinism_report");
  ASSERT_TRUE(run_all(root, {{"a", "--threads 2"}, {"b", "--threads 1"}}));
  const auto report = [](const fs::path& f) { return f == "report.html" || f == "report.pdf" || f.begin()->string() == "report_assets"; };
  EXPECT_GE(expect_same(root / "a", root / "b", report), 2);
}

}  // namespace
