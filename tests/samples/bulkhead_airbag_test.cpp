// Tests samples/bulkhead-airbag-belt: the inflatable lap belt's bag rides its belt (its frame
// rebuilt here from the snapshot's lap path), and it lowers the passenger's HIC against the same
// run without it (docs/airbag.md, "The bulkhead sample", gives both numbers).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <regex>

#include "fe_run_util.h"

namespace {

using fe_samples::run_deck;
using fe_samples::sample_deck;

const char* const kNoFiles = "--no-frames --no-report --set output.animation=false";

// The point half the polyline's length along it.
Eigen::Vector3d half_way(const std::vector<Eigen::Vector3d>& line) {
  double total = 0.0;
  for (size_t k = 0; k + 1 < line.size(); ++k) total += (line[k + 1] - line[k]).norm();
  double s = 0.5 * total;
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const double d = (line[k + 1] - line[k]).norm();
    if (s <= d && d > 0.0) return line[k] + (s / d) * (line[k + 1] - line[k]);
    s -= d;
  }
  return line.back();
}

const sim::SnapBelt& belt_named(const sim::Snapshot& s, const std::string& name) {
  for (const sim::SnapBelt& b : s.belts)
    if (b.name == name) return b;
  throw std::runtime_error("no belt " + name);
}

// At every snapshot the bag's axes are the belt frame (y along the lap path to the left, x forward
// normal to it and to the sled's z, z = x × y) and its drawn centre is the path's middle plus the
// scaled offset (0.25, 0, 0.35) m in that frame, to 1e-12 m; it deploys, and it travels with the
// belt (the pelvis moves forward some centimetres).
TEST(BulkheadAirbag, BeltBagRidesItsBeltSegment) {
  const auto run = run_deck(sample_deck("bulkhead-airbag-belt"), std::string(kNoFiles) + " --set solver.t_end=0.15");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  ASSERT_TRUE(run.recording);
  const Eigen::Vector3d offset(0.25, 0.0, 0.35);
  double full = 0.0;
  std::optional<Eigen::Vector3d> first_mount;
  double travel = 0.0;
  for (const sim::Snapshot& s : run.recording->snapshots) {
    ASSERT_EQ(s.airbags.size(), 1u);
    const sim::SnapAirbag& bag = s.airbags[0];
    const std::vector<Eigen::Vector3d>& lap = belt_named(s, "lap.lap").path_W;
    Eigen::Vector3d y = lap.back() - lap.front();
    if (y.dot(s.R_WS.col(1)) < 0.0) y = -y;
    y.normalize();
    const Eigen::Vector3d x = y.cross(s.R_WS.col(2)).normalized();
    Eigen::Matrix3d R;
    R << x, y, x.cross(y);
    EXPECT_LT((bag.R_WB - R).norm(), 1e-12) << "t = " << s.time;
    const Eigen::Vector3d mount = half_way(lap);
    EXPECT_LT((bag.p_WO - (mount + bag.scale * (R * offset))).norm(), 1e-12) << "t = " << s.time;
    full = std::max(full, bag.scale);
    if (!first_mount) first_mount = mount - s.p_WS;
    travel = std::max(travel, (mount - s.p_WS - *first_mount).norm());
  }
  EXPECT_EQ(full, 1.0);       // it deployed and became taut
  EXPECT_GT(travel, 0.02);    // and the belt, with it, moved relative to the sled
}

// A criterion's value in summary.json's first occupant.
double criterion(const std::string& summary, const std::string& id) {
  std::smatch m;
  if (!std::regex_search(summary, m, std::regex("\"id\":\\s*\"" + id + "\"[^}]*?\"value\":\\s*([0-9.eE+-]+)")))
    throw std::runtime_error("no " + id + " in summary.json");
  return std::stod(m[1]);
}

// The bag lowers HIC against the run without it (--set airbags.0.enabled=false). The head reaches
// the bulkhead in both runs, so the 25.562 "hic" is taken over the head's contact in both, and
// HIC15 and HIC36 over the same windows.
TEST(BulkheadAirbag, BagLowersTheHicAgainstTheBulkhead) {
  const auto with = run_deck(sample_deck("bulkhead-airbag-belt"), kNoFiles);
  const auto without = run_deck(sample_deck("bulkhead-airbag-belt"), std::string(kNoFiles) + " --set airbags.0.enabled=false");
  ASSERT_LE(with.result.exit_code, 1) << with.result.output;
  ASSERT_LE(without.result.exit_code, 1) << without.result.output;
  for (const char* id : {"hic", "hic15", "hic36"}) {
    const double a = criterion(with.summary, id), b = criterion(without.summary, id);
    RecordProperty(std::string(id) + "_with_bag", std::to_string(a));
    RecordProperty(std::string(id) + "_without_bag", std::to_string(b));
    EXPECT_LT(a, 0.5 * b) << id << " with the bag " << a << ", without " << b;
  }
  EXPECT_NE(with.summary.find("over the head contact"), std::string::npos);
  EXPECT_NE(without.summary.find("over the head contact"), std::string::npos);
}

}  // namespace
