// Tests GlRenderer::draw with a view's static layer (ViewPlan::fixed: the grid, drawn once and
// copied into every frame, only the rectangle the moving geometry can touch drawn and resolved)
// against drawing the whole frame anew (frame_draw_list: scene + grid in one list).
#include <gtest/gtest.h>

#include "image_checks.h"
#include "render/frame.h"
#include "render/gl_renderer.h"
#include "render/palette.h"
#include "synthetic_scene.h"

namespace {

class StaticLayer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!render::gl_compiled_in()) GTEST_SKIP() << "built without OSMesa";
    std::string why;
    gl = render::GlRenderer::create(4, &why);
    ASSERT_TRUE(gl) << why;
  }

  static sim::ViewSpec view(const char* name, const char* preset, bool perspective, bool riding) {
    sim::ViewSpec v;
    v.name = name;
    v.preset = preset;
    v.perspective = perspective;
    v.ride_on_sled = riding;
    v.force_arrows = true;
    v.width = 320, v.height_px = 240;
    return v;
  }

  // Frame `f` of `plan` drawn whole, and from the static layer.
  std::pair<render::Image, render::Image> both(render::GlRenderer& r, const render::ViewPlan& plan, size_t f) const {
    const render::Camera camera = render::frame_camera(plan, rec.snapshots[f]);
    const render::SceneStyle style;
    render::Image whole = r.draw(render::frame_draw_list(plan, rec, f, scales, style), camera, render::kBackground);
    render::Image layered =
        r.draw(render::frame_scene_list(plan, rec, f, scales, style), camera, render::kBackground, &plan.fixed);
    return {std::move(whole), std::move(layered)};
  }

  // The sled moves at 12 m/s: a ground-fixed camera sees the seat and the floor go by.
  sim::Recording rec = render_test::seated_recording(5, 12.0);
  render::EventScales scales = render::event_scales(rec, render::BeamColouring::Stress);
  std::unique_ptr<render::GlRenderer> gl;
};

TEST_F(StaticLayer, GroundFixedFramesEqualRedrawnOnesPixelForPixel) {
  // Rasterisation is deterministic: the grid drawn once, copied, and the scene drawn over it in a
  // rectangle give the bytes of clearing and drawing grid and scene again, frame after frame
  // (the layer kept across the frames and across whole-frame draws in between).
  for (const auto& v : {view("left", "left", false, false), view("oblique", "oblique", true, false)}) {
    const render::ViewPlan plan = render::plan_view(v, rec);
    ASSERT_FALSE(plan.fixed.lines.empty());
    for (size_t f = 0; f < rec.snapshots.size(); ++f) {
      const auto [whole, layered] = both(*gl, plan, f);
      EXPECT_TRUE(whole == layered) << v.name << " frame " << f;
    }
  }
}

TEST_F(StaticLayer, AViewWithoutAGridHasAnEmptyLayerAndTheSamePixels) {
  sim::ViewSpec v = view("bare", "oblique", true, false);
  v.grid = false;
  const render::ViewPlan plan = render::plan_view(v, rec);
  EXPECT_TRUE(plan.fixed.lines.empty());
  for (size_t f = 0; f < rec.snapshots.size(); ++f) {
    const auto [whole, layered] = both(*gl, plan, f);
    EXPECT_TRUE(whole == layered) << "frame " << f;
  }
}

TEST_F(StaticLayer, ViewsTakingTurnsOnOneRendererEachGetTheirOwnLayer) {
  const render::ViewPlan left = render::plan_view(view("left", "left", false, false), rec);
  const render::ViewPlan oblique = render::plan_view(view("oblique", "oblique", true, false), rec);
  for (size_t f = 0; f < rec.snapshots.size(); ++f)
    for (const auto* plan : {&left, &oblique}) {
      const auto [whole, layered] = both(*gl, *plan, f);
      EXPECT_TRUE(whole == layered) << plan->spec.name << " frame " << f;
    }
}

TEST_F(StaticLayer, ViewsOfDifferentSizesTakingTurnsResizeAndRedrawTheLayer) {
  sim::ViewSpec small = view("small", "oblique", true, false);
  small.width = 200, small.height_px = 150;
  const render::ViewPlan left = render::plan_view(view("left", "left", false, false), rec);
  const render::ViewPlan oblique = render::plan_view(small, rec);
  for (size_t f = 0; f < rec.snapshots.size(); f += 2)
    for (const auto* plan : {&left, &oblique}) {
      const auto [whole, layered] = both(*gl, *plan, f);
      EXPECT_EQ(layered.width, plan->spec.width);
      EXPECT_TRUE(whole == layered) << plan->spec.name << " frame " << f;
    }
}

TEST_F(StaticLayer, AnotherBackgroundDrawsTheLayerAgain) {
  const render::ViewPlan plan = render::plan_view(view("left", "left", false, false), rec);
  const render::Camera camera = render::frame_camera(plan, rec.snapshots[2]);
  const render::DrawList scene = render::frame_scene_list(plan, rec, 2, scales, {});
  const render::DrawList whole = render::frame_draw_list(plan, rec, 2, scales, {});
  for (const render::Rgba bg : {render::kBackground, render::Rgba{20, 30, 60, 255}, render::kBackground})
    EXPECT_TRUE(gl->draw(whole, camera, bg) == gl->draw(scene, camera, bg, &plan.fixed)) << int(bg.r);
}

TEST_F(StaticLayer, AnEmptySceneIsTheLayerAlone) {
  const render::ViewPlan plan = render::plan_view(view("left", "left", false, false), rec);
  render::DrawList grid_only;
  grid_only.lines = plan.fixed.lines;  // a ground-fixed camera: F = W
  const render::Image layered = gl->draw({}, plan.rig.camera_F, render::kBackground, &plan.fixed);
  EXPECT_TRUE(gl->draw(grid_only, plan.rig.camera_F, render::kBackground) == layered);
  const auto grid = render_test::coverage(layered, render::kBackground, 10.0);
  EXPECT_GT(grid.fraction(layered), 0.01);  // the grid's lines are there
}

TEST_F(StaticLayer, GeometryBehindTheEyeFallsBackToTheWholeFrame) {
  // A perspective eye standing on the floor quad: some of its corners are behind the eye plane,
  // their projections unbounded, so the whole frame is drawn and resolved: still the same pixels.
  render::ViewPlan plan = render::plan_view(view("oblique", "oblique", true, false), rec);
  render::Camera camera = plan.rig.camera_F;
  camera.eye = Eigen::Vector3d(0.1, 0.05, 0.6);
  camera.target = Eigen::Vector3d(0.0, 0.0, 0.6);
  plan.fixed.camera_F = camera;
  bool behind = false;  // the case under test: a corner at or behind the eye plane
  for (const auto& s : rec.snapshots[1].surfaces)
    for (const auto& c : s.corners_W) behind = behind || (c - camera.eye).dot(camera.forward()) <= 0.0;
  ASSERT_TRUE(behind);
  render::DrawList whole = render::build_draw_list(rec.snapshots[1], rec.scene, scales, {}, &camera);
  const render::DrawList scene = whole;
  whole.lines.insert(whole.lines.begin(), plan.fixed.lines.begin(), plan.fixed.lines.end());  // layer first
  EXPECT_TRUE(gl->draw(whole, camera, render::kBackground) == gl->draw(scene, camera, render::kBackground, &plan.fixed));
}

TEST_F(StaticLayer, WithoutMultisamplingTheLayerIsDrawnIntoEachFrame) {
  std::string why;
  const auto single = render::GlRenderer::create(0, &why);
  ASSERT_TRUE(single) << why;
  const render::ViewPlan plan = render::plan_view(view("oblique", "oblique", true, false), rec);
  for (size_t f = 0; f < rec.snapshots.size(); f += 2) {
    const auto [whole, layered] = both(*single, plan, f);
    EXPECT_TRUE(whole == layered) << "frame " << f;
  }
}

TEST_F(StaticLayer, ASledRidingLayerIsTheGridInTheSledFrameAndDiffersOnlyByRounding) {
  // Riding, the grid is fixed in S and so in the image: the layer draws it once in S with the
  // rig's camera in S. Redrawn, it was carried to W and seen by the camera carried to W on every
  // frame: the same lines up to float rounding, so at most a few edge samples differ.
  const render::ViewPlan plan = render::plan_view(view("riding", "oblique", true, true), rec);
  for (size_t f = 0; f < rec.snapshots.size(); ++f) {
    const auto [whole, layered] = both(*gl, plan, f);
    const auto d = render_test::difference(whole, layered);
    // Bounds: a rounding-level shift of a 1 px grey line changes a sample's coverage on a
    // handful of pixels of 76,800; more than 0.2 % or a mean of 0.05 grey levels is a real
    // difference (a misplaced layer moves whole lines: several % of the pixels).
    EXPECT_LT(d.fraction_large, 0.002) << "frame " << f;
    EXPECT_LT(d.mean_abs, 0.05) << "frame " << f;
  }
  // The first frame's camera is the rig's (the sled at its start pose): the same bytes there.
  const render::Camera camera0 = render::frame_camera(plan, rec.snapshots[0]);
  const render::Camera rig = plan.rig.camera_F;
  if (camera0.eye == rig.eye && camera0.target == rig.target && camera0.up == rig.up) {
    const auto [whole, layered] = both(*gl, plan, 0);
    EXPECT_TRUE(whole == layered);
  }
}

TEST_F(StaticLayer, ALayerOfAnotherSizeIsRefused) {
  render::ViewPlan plan = render::plan_view(view("left", "left", false, false), rec);
  render::Camera camera = render::frame_camera(plan, rec.snapshots[0]);
  camera.width = 160;
  EXPECT_THROW(gl->draw({}, camera, render::kBackground, &plan.fixed), std::invalid_argument);
}

}  // namespace
