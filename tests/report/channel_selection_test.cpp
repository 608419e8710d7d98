// Tests report/build_common.cpp: the channel naming convention of report/channel_names.h picks
// the right channels for each panel, adds resultants, splits crowded panels, drops nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "report/build_common.h"
#include "report/channel_names.h"
#include "synthetic_recording.h"

namespace report {
namespace {

const Panel* find_panel(const std::vector<Panel>& panels, const std::string& id) {
  for (const Panel& p : panels)
    if (p.id == id) return &p;
  return nullptr;
}

TEST(GlobMatch, StarMatchesAnyRunIncludingDots) {
  EXPECT_TRUE(glob_match("center.head.accel.*", "center.head.accel.x"));
  EXPECT_FALSE(glob_match("center.head.accel.*", "left.head.accel.x"));
  EXPECT_TRUE(glob_match("*belt*", "belt.center.lap_left.force"));
  EXPECT_TRUE(glob_match("center.*cushion*", "center.seat_cushion.force"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_FALSE(glob_match("a*b", "acd"));
  EXPECT_TRUE(glob_match("a*b*c", "axxbyyc"));
}

TEST(CollectPanels, OnePanelPerTopicAndOccupant) {
  const sim::Recording rec = report_test::make_recording();
  const std::vector<Panel> panels = collect_panels(rec);
  for (const char* occ : {"left", "center", "right"})
    for (const char* topic : {"head_accel", "chest_accel", "pelvis_accel", "lumbar", "femur", "cushion"})
      EXPECT_NE(find_panel(panels, std::string(topic) + "_" + occ), nullptr) << topic << " " << occ;
  EXPECT_NE(find_panel(panels, "seat_reactions"), nullptr);
  EXPECT_NE(find_panel(panels, "seat_moments"), nullptr);
  EXPECT_NE(find_panel(panels, "absorber"), nullptr);
  EXPECT_NE(find_panel(panels, "energy"), nullptr);
  // Nine belt channels exceed kMaxSeriesPerPanel = 8: split in two.
  ASSERT_NE(find_panel(panels, "belts_1"), nullptr);
  ASSERT_NE(find_panel(panels, "belts_2"), nullptr);
  EXPECT_EQ(find_panel(panels, "belts_1")->curves.size() + find_panel(panels, "belts_2")->curves.size(), 9u);
  for (const Panel& p : panels) EXPECT_LE(p.curves.size(), static_cast<size_t>(channels::kMaxSeriesPerPanel)) << p.id;
  // The femur panel holds femur channels of that occupant only.
  for (const Curve& c : find_panel(panels, "femur_right")->curves) EXPECT_EQ(c.name.rfind("right.femur", 0), 0u) << c.name;
}

TEST(CollectPanels, ResultantLeadsAndIsTheNormOfTheComponents) {
  const sim::Recording rec = report_test::make_recording();
  const std::vector<Panel> panels = collect_panels(rec);
  const Panel* head = find_panel(panels, "head_accel_center");
  ASSERT_NE(head, nullptr);
  ASSERT_EQ(head->curves.size(), 4u);
  EXPECT_EQ(head->curves[0].name, "center.head.accel.res");
  const sim::Channel* x = rec.find("center.head.accel.x");
  const sim::Channel* y = rec.find("center.head.accel.y");
  const sim::Channel* z = rec.find("center.head.accel.z");
  for (size_t i = 0; i < rec.time.size(); i += 37) {
    const double expected = std::sqrt(x->values[i] * x->values[i] + y->values[i] * y->values[i] + z->values[i] * z->values[i]);
    EXPECT_NEAR(head->curves[0].values[i], expected, 1e-9 * (1.0 + expected));
  }
}

TEST(CollectPanels, EveryChannelIsPlottedOrListed) {
  const sim::Recording rec = report_test::make_recording();
  const std::vector<Panel> panels = collect_panels(rec);
  const auto rest = unplotted_channels(rec, panels);
  ASSERT_EQ(rest.size(), 1u);  // the synthetic head angle channel matches no topic
  EXPECT_EQ(rest[0]->name, "center.head.angle.y");
}

// Issue 18: a three-point belt's never-loaded lap stub plotted as a flat 0 kN line. A channel 0
// throughout leaves its panel for the table of other channels, where its 0 peaks show, unless a
// test curve is overlaid on it.
TEST(CollectPanels, AChannelZeroThroughoutIsListedNotPlotted) {
  sim::Recording rec = report_test::make_recording();
  const size_t stub = rec.add_channel("belt.shoulder.lap.force", "N", "belts", "force");
  rec.channels[stub].values.assign(rec.time.size(), 0.0);
  const auto plotted = [](const std::vector<Panel>& panels, const std::string& name) {
    for (const Panel& p : panels)
      for (const Curve& c : p.curves)
        if (c.name == name) return true;
    return false;
  };
  std::vector<Panel> panels = collect_panels(rec);
  EXPECT_FALSE(plotted(panels, "belt.shoulder.lap.force"));
  const auto rest = unplotted_channels(rec, panels);
  EXPECT_TRUE(std::any_of(rest.begin(), rest.end(), [](const sim::Channel* c) { return c->name == "belt.shoulder.lap.force"; }));
  sim::TestOverlay overlay;
  overlay.sim_channel = "belt.shoulder.lap.force";
  rec.test_data.push_back(overlay);
  EXPECT_TRUE(plotted(collect_panels(rec), "belt.shoulder.lap.force"));
}

TEST(AxisLabel, QuantityAndDisplayUnit) {
  EXPECT_EQ(axis_label("acceleration", "m/s^2", sim::UnitSystem::SI), "Acceleration [g]");
  EXPECT_EQ(axis_label("force", "N", sim::UnitSystem::English), "Force [lbf]");
  EXPECT_EQ(axis_label("force", "N", sim::UnitSystem::SI), "Force [kN]");
}

}  // namespace
}  // namespace report
