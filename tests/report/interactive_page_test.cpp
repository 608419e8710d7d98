// Tests what report/interactive_page.cpp puts into report.html for the interactive report: the
// base64 of animation.glb, the plots' JSON (only time histories, display values, roles), and
// JSON that cannot close its <script> element.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report/base64.h"
#include "report/interactive_page.h"
#include "report/plot_json.h"

namespace report {
namespace {

namespace fs = std::filesystem;

TEST(Base64, Rfc4648Vectors) {
  const std::pair<std::string, std::string> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="},  {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}, {std::string("\xff\x00\x80", 3), "/wCA"}};
  for (const auto& [bytes, text] : vectors) EXPECT_EQ(base64(bytes), text) << bytes;
}

Figure time_plot() {
  PlotSpec p{"Head acceleration </script>", "Time [ms]", "Acceleration [g]", {}, true};
  Series sim{"center.head.accel.x", {0.0, 1.0, 2.0}, {0.1234567891, NAN, -3.0}, palette(0)};
  Series test{"test 11HEAD & co", {0.0, 2.0}, {0.0, 1.0}, palette(0), Dash::Dashed};
  test.role = SeriesRole::Test;
  p.series = {sim, test};
  return Figure{"head", "caption", p};
}

TEST(PlotJson, TimeHistoryWithRolesRoundedValuesAndGaps) {
  const std::optional<nlohmann::json> j = plot_json(time_plot());
  ASSERT_TRUE(j);
  EXPECT_EQ((*j)["figure"], "fig-head");
  EXPECT_EQ((*j)["x_label"], "Time [ms]");
  EXPECT_EQ((*j)["y_label"], "Acceleration [g]");
  EXPECT_DOUBLE_EQ((*j)["x_to_s"].get<double>(), 1e-3);
  const nlohmann::json& s = (*j)["series"];
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0]["role"], "simulation");
  EXPECT_EQ(s[1]["role"], "test");
  EXPECT_EQ(s[1]["dash"], "dashed");
  EXPECT_DOUBLE_EQ(s[0]["y"][0].get<double>(), 0.1235) << "on a grid of 1e-4 of the y span (3.12)";
  EXPECT_TRUE(s[0]["y"][1].is_null()) << "a NaN is a gap";
  EXPECT_EQ(s[0]["color"].get<std::string>().size(), 7u);
}

TEST(PlotJson, OnlyPlotsOverTime) {
  Figure path = time_plot();
  std::get<PlotSpec>(path.body).x_label = "x (forward) [mm]";
  EXPECT_FALSE(plot_json(path));
  EXPECT_FALSE(plot_json(Figure{"shape", "", ShapeSpec{}}));
}

TEST(InteractivePage, DataCannotCloseItsScriptAndScriptsLoadInOrder) {
  Document doc;
  doc.sections.push_back(Section{"th", "Time histories", {time_plot()}});
  InteractiveInputs in;
  in.snapshot_times = {0.0, 0.005, 0.010};
  in.js_modules = "/nonexistent";  // no three.js: the plots alone
  const InteractivePage page = interactive_page(doc, in, SEATSIM_TEMPLATE_DIR);
  for (const char* c : {"<", ">", "&"}) EXPECT_EQ(page.data_json.find(c), std::string::npos) << c;
  const nlohmann::json data = nlohmann::json::parse(page.data_json);
  EXPECT_EQ(data["plots"][0]["title"], "Head acceleration </script>");
  EXPECT_FALSE(data["animation"].get<bool>());
  EXPECT_DOUBLE_EQ(data["t_end"].get<double>(), 0.010);
  ASSERT_FALSE(page.scripts.empty());
  EXPECT_EQ(page.scripts.front(), "cursor.js") << "the others listen to the cursor";
}

TEST(InteractivePage, EmbedsAnimationGlbAsBase64) {
  const fs::path glb = fs::temp_directory_path() / "seatsim_interactive_page_test.glb";
  std::ofstream(glb, std::ios::binary) << "glTF";
  InteractiveInputs in;
  in.animation_glb = glb;
  in.js_modules = "/nonexistent";
  const InteractivePage page = interactive_page(Document{}, in, SEATSIM_TEMPLATE_DIR);
  fs::remove(glb);
  bool found = false;
  for (const HtmlAsset& a : page.assets)
    if (a.name == "animation_glb.js") found = a.content.find("\"" + base64("glTF") + "\"") != std::string::npos;
  EXPECT_TRUE(found);
  EXPECT_TRUE(nlohmann::json::parse(page.data_json)["animation"].get<bool>());
}

}  // namespace
}  // namespace report
