// Tests the gas bag in the frames (render/scene_builder.cpp add_airbags, render/draw_list.cpp
// add_clipped_ellipsoid) and in animation.glb (render/gltf_export.cpp add_airbags): translucent,
// unfolded to its snapshot's scale, flattened where an occupant presses into it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "gltf_checks.h"
#include "image_checks.h"
#include "render/gl_renderer.h"
#include "render/gltf_export.h"
#include "render/image.h"
#include "render/palette.h"
#include "render/scene_builder.h"
#include "synthetic_scene.h"

namespace {

using render_test::colour_distance;

// Orthographic camera on +y looking at the origin, z up: image column = 100 − 200·x, row = 100 − 200·z.
render::Camera side_camera() {
  render::Camera c;
  c.eye = {0, 5, 0};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  c.ortho_height = 1.0;
  c.width = c.height = 200;
  c.far_clip = 20;
  return c;
}
int column(double x) { return static_cast<int>(100.0 - 200.0 * x); }

// A sphere bag of radius 0.2 m at x = 0.25, taut, with the occupant's plane n = −x at x = 0.12
// (the bag keeps n·x ≤ −0.12), and, when `torso`, a blue occupant sphere inside the bag.
sim::Snapshot bag_snapshot(bool with_bag, bool torso) {
  sim::Snapshot s;
  if (torso) {
    sim::SnapEllipsoid e;
    e.body = e.name = "upper_torso";
    e.region = sim::BodyRegion::Torso;
    e.p_WE = {0.30, 0, 0};
    e.semi_axes = Eigen::Vector3d::Constant(0.06);
    s.ellipsoids.push_back(e);
  }
  if (with_bag) {
    sim::SnapAirbag bag;
    bag.name = "lap_bag";
    bag.p_WO = {0.25, 0, 0};
    bag.semi_axes = Eigen::Vector3d::Constant(0.2);
    bag.scale = 1.0;
    bag.planes.push_back({-Eigen::Vector3d::UnitX(), -0.12});
    s.airbags.push_back(bag);
  }
  return s;
}

class AirbagDraw : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!render::gl_compiled_in()) GTEST_SKIP() << "built without OSMesa";
    std::string why;
    gl_ = render::GlRenderer::create(4, &why);
    ASSERT_TRUE(gl_) << why;
  }
  render::Image draw(const sim::Snapshot& s) {
    const render::Camera camera = side_camera();
    const render::DrawList list = render::build_draw_list(s, {}, render::EventScales{}, render::SceneStyle{}, &camera);
    return gl_->draw(list, camera, render::kBackground);
  }
  std::unique_ptr<render::GlRenderer> gl_;
};

// Where only the bag is, the white behind it takes the bag's gold: neither white nor black, red
// and green well above blue. Where the occupant is inside it, the occupant still shows (its colour
// nearer than the bag's over white), tinted (not the occupant's colour unchanged).
TEST_F(AirbagDraw, BagIsTranslucentGoldAndTheOccupantShowsThroughIt) {
  const render::Image with = draw(bag_snapshot(true, true));
  const render::Image without = draw(bag_snapshot(false, true));
  render::write_png(with, render_test::output_dir("airbag_translucent") / "frame.png");
  const render::Rgba bag_only = with.at(column(0.25), 100 - 30);  // z = 0.15: the bag, above the torso
  EXPECT_GT(colour_distance(bag_only, render::kBackground), 40.0);
  EXPECT_GT(bag_only.r, bag_only.b + 40);
  EXPECT_GT(bag_only.g, bag_only.b + 20);
  EXPECT_GT(bag_only.r + bag_only.g + bag_only.b, 3 * 120) << "the bag is too dark to see through";
  const render::Rgba torso_in_bag = with.at(column(0.30), 100);
  const render::Rgba torso_alone = without.at(column(0.30), 100);
  EXPECT_GT(colour_distance(torso_in_bag, torso_alone), 10.0) << "no bag drawn over the occupant";
  EXPECT_LT(colour_distance(torso_in_bag, torso_alone), colour_distance(torso_in_bag, bag_only))
      << "the bag hides the occupant";
  EXPECT_EQ(render_test::coverage(with, render::kBackground, 40.0).black, 0);
}

// The silhouette stops at the contact plane x = 0.12 (column 76), not at the sphere's x = 0.05
// (column 90): on the bag's middle row the last coloured column is the plane's, within a pixel.
TEST_F(AirbagDraw, ContactPlaneFlattensTheSilhouette) {
  const render::Image im = draw(bag_snapshot(true, false));
  render::write_png(im, render_test::output_dir("airbag_flattened") / "frame.png");
  int last = -1;
  for (int x = 0; x < im.width; ++x)
    if (colour_distance(im.at(x, 100), render::kBackground) > 20.0) last = x;
  EXPECT_NEAR(last, 100.0 - 200.0 * 0.12, 1.5);
  int first = im.width;  // the far side is the sphere's own: x = 0.45, column 10
  for (int x = im.width - 1; x >= 0; --x)
    if (colour_distance(im.at(x, 100), render::kBackground) > 20.0) first = x;
  EXPECT_NEAR(first, 100.0 - 200.0 * 0.45, 1.5);
}

// A folded bag (scale 0) draws nothing; half unfolded, its outline is half as tall.
TEST_F(AirbagDraw, UnfoldingScalesTheBag) {
  sim::Snapshot s = bag_snapshot(true, false);
  s.airbags[0].planes.clear();
  s.airbags[0].scale = 0.0;
  EXPECT_EQ(render_test::coverage(draw(s), render::kBackground, 20.0).pixels, 0);
  s.airbags[0].scale = 0.5;
  const auto c = render_test::coverage(draw(s), render::kBackground, 20.0);
  EXPECT_NEAR(c.y1 - c.y0 + 1, 200.0 * 0.2, 2.0);  // 2 × 0.1 m at 200 px/m
}

// animation.glb has a node per bag under "airbags", scale keyed from folded to full, and passes
// the Khronos validator.
TEST(AirbagGltf, BagNodeIsAnimatedAndTheFileValidates) {
  sim::Recording rec = render_test::seated_recording(5);
  for (size_t k = 0; k < rec.snapshots.size(); ++k) {
    sim::SnapAirbag bag;
    bag.name = "lap_bag";
    bag.p_WO = {0.35, 0, 0.8 + 0.01 * k};
    bag.semi_axes = {0.18, 0.25, 0.30};
    bag.scale = std::min(1.0, 0.3 * k);
    rec.snapshots[k].airbags.push_back(bag);
  }
  const auto path = render_test::output_dir("gltf_airbag") / "animation.glb";
  render::write_gltf_animation(rec, path);
  const gltf_checks::Validation v = gltf_checks::validate(path);
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("\"errors\":0,"), std::string::npos) << v.output;
  const tinygltf::Model m = gltf_checks::load_glb(path);
  const int node = gltf_checks::node_named(m, "airbag_lap_bag");
  ASSERT_GE(m.nodes[node].mesh, 0);
  bool scale_keyed = false;
  for (const tinygltf::AnimationChannel& c : m.animations.at(0).channels) {
    if (c.target_node != node || c.target_path != "scale") continue;
    scale_keyed = true;
    const std::vector<float> s = gltf_checks::floats(m, m.animations[0].samplers[c.sampler].output);
    ASSERT_EQ(s.size(), 15u);
    EXPECT_EQ(s[0], 0.0f);                  // folded at the first key
    EXPECT_NEAR(s[12 + 2], 0.30, 1e-6);     // full at the last: its c semi-axis
  }
  EXPECT_TRUE(scale_keyed);
  const int material = m.meshes.at(m.nodes[node].mesh).primitives.at(0).material;
  EXPECT_EQ(m.materials.at(material).alphaMode, "BLEND");
}

}  // namespace
