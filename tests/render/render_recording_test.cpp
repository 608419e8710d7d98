// Tests render/render_recording.cpp: the files it writes, byte-identical reruns and thread
// counts, the skip path without GL, and a plausible picture (not black, not empty, not cropped).
#include <gtest/gtest.h>

#include "image_checks.h"
#include "render/palette.h"
#include "render/render_recording.h"
#include "synthetic_scene.h"

namespace {

namespace fs = std::filesystem;
using render_test::file_bytes;
using render_test::output_dir;

render::RenderOptions small_options() {
  render::RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.video = false;
  return o;
}

std::vector<sim::ViewSpec> two_views() {
  sim::ViewSpec left;
  left.name = "left";
  left.preset = "left";
  sim::ViewSpec oblique;
  oblique.name = "oblique";
  oblique.preset = "oblique";
  oblique.perspective = true;
  oblique.force_arrows = true;
  return {left, oblique};
}

TEST(RenderRecording, SkipReasonIsGivenWithoutGl) {
  const sim::Recording rec = render_test::seated_recording(3);
  render::RenderOptions o = small_options();
  EXPECT_EQ(render::frame_skip_reason(rec, o, true), "");
  EXPECT_NE(render::frame_skip_reason(rec, o, false).find("without OSMesa"), std::string::npos);
  o.use_gl = false;
  EXPECT_NE(render::frame_skip_reason(rec, o, true), "");
  EXPECT_NE(render::frame_skip_reason(sim::Recording{}, small_options(), true).find("no snapshots"), std::string::npos);
}

TEST(RenderRecording, WithoutGlWritesOnlyTheAnimation) {
  const sim::Recording rec = render_test::seated_recording(3);
  render::RenderOptions o = small_options();
  o.use_gl = false;  // the path a build without OSMesa takes
  const fs::path out = output_dir("no_gl");
  const render::RenderResult r = render::render_recording(rec, out, o);
  EXPECT_TRUE(r.frames_skipped);
  EXPECT_FALSE(r.skip_reason.empty());
  EXPECT_EQ(r.frames_written, 0u);
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_TRUE(fs::exists(out / "animation.glb"));
  EXPECT_NE(render::describe(r).find(r.skip_reason), std::string::npos);
  EXPECT_NE(render::describe(r).find("animation.glb"), std::string::npos);
}

TEST(RenderRecording, ABuildWithoutOsmesaSaysSoAndStillWritesTheAnimation) {
  if (render::gl_compiled_in()) GTEST_SKIP() << "this build has OSMesa";
  const fs::path out = output_dir("no_osmesa");
  const render::RenderResult r = render::render_recording(render_test::seated_recording(2), out, small_options());
  EXPECT_TRUE(r.frames_skipped);
  EXPECT_NE(r.skip_reason.find("without OSMesa"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "animation.glb"));
}

TEST(RenderRecording, ResolvesViewsAndRejectsDuplicates) {
  sim::Recording rec = render_test::seated_recording(2);
  render::RenderOptions o;
  o.width = 640;
  auto views = render::resolve_views(rec, o);
  ASSERT_EQ(views.size(), 1u);  // a default view when the scene names none
  EXPECT_EQ(views[0].width, 640);
  rec.scene.views = two_views();
  rec.scene.views[1].name = "left";
  EXPECT_THROW(render::resolve_views(rec, o), std::invalid_argument);
  rec.scene.views[1].name = "../escape";
  EXPECT_THROW(render::resolve_views(rec, o), std::invalid_argument);
  rec.scene.views[1].name = "oblique_2.hi-res";
  EXPECT_EQ(render::resolve_views(rec, o).size(), 2u);
}

class WithGl : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!render::gl_compiled_in()) GTEST_SKIP() << "built without OSMesa";
  }
};

TEST_F(WithGl, WritesEveryFrameOfEveryViewAStripAndTheAnimation) {
  sim::Recording rec = render_test::seated_recording(5);
  rec.scene.views = two_views();
  const fs::path out = output_dir("files");
  const render::RenderResult r = render::render_recording(rec, out, small_options());
  ASSERT_FALSE(r.frames_skipped) << r.skip_reason;
  EXPECT_EQ(r.frames_written, 10u);
  for (const char* view : {"left", "oblique"}) {
    for (int i = 0; i < 5; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", i);
      const fs::path p = out / "frames" / view / name;
      ASSERT_TRUE(fs::exists(p)) << p;
      const render::Image im = render::read_png(p);
      EXPECT_EQ(im.width, 320);
      EXPECT_EQ(im.height, 240);
    }
    const render::Image strip = render::read_png(out / "frames" / view / "strip.png");
    EXPECT_GT(strip.width, 4 * 160);  // four strip times, each a half-size frame
    for (const auto& e : fs::directory_iterator(out / "frames" / view))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary file left: " << e.path();
  }
  EXPECT_TRUE(fs::exists(out / "animation.glb"));
  EXPECT_EQ(render::describe(r).rfind("rendered 10 frames in 2 view(s): left, oblique", 0), 0u) << render::describe(r);
}

TEST_F(WithGl, FramesShowTheSceneWholeAndLabelled) {
  sim::Recording rec = render_test::seated_recording(3);
  rec.scene.views = two_views();
  const fs::path out = output_dir("plausible");
  render::render_recording(rec, out, small_options());
  for (const char* view : {"left", "oblique"}) {
    const render::Image im = render::read_png(out / "frames" / view / "frame_0002.png");
    // Object pixels: far from white, farther than the grid lines (~60) and the translucent floor (~50).
    const auto c = render_test::coverage(im, render::kBackground, 100.0);
    EXPECT_GT(c.fraction(im), 0.06) << view << ": frame nearly empty";
    EXPECT_LT(c.fraction(im), 0.60) << view << ": frame nearly full";
    EXPECT_LT(c.black, im.width * im.height / 20) << view << ": frame black";
    // Not cropped: nothing, scene or text, touches the outer 4 px.
    EXPECT_GE(c.x0, 4) << view;
    EXPECT_LE(c.x1, im.width - 5) << view;
    EXPECT_GE(c.y0, 4) << view;
    EXPECT_LE(c.y1, im.height - 5) << view;
    // Labelled: the title band (top 70 px) holds dark text pixels.
    long ink = 0;
    for (int y = 0; y < 70; ++y)
      for (int x = 0; x < 200; ++x) ink += im.at(x, y).r < 90;
    EXPECT_GT(ink, 200) << view << ": no title text";
  }
}

TEST_F(WithGl, TwoRunsAreByteIdenticalAndThreadCountDoesNotMatter) {
  sim::Recording rec = render_test::seated_recording(6);
  rec.scene.views = two_views();
  render::RenderOptions one = small_options();
  one.threads = 1;
  render::RenderOptions two = small_options();
  two.threads = 2;
  const fs::path a = output_dir("det_a"), b = output_dir("det_b"), c = output_dir("det_c");
  render::render_recording(rec, a, one);
  render::render_recording(rec, b, one);
  render::render_recording(rec, c, two);
  size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    const std::string bytes = file_bytes(e.path());
    EXPECT_EQ(bytes, file_bytes(b / rel)) << rel << " differs between two runs";
    EXPECT_EQ(bytes, file_bytes(c / rel)) << rel << " differs between 1 and 2 threads";
    ++compared;
  }
  EXPECT_EQ(compared, 2u * (6 + 1) + 1);  // frames and a strip per view, and the animation
}

// `seatsim render` makes its contexts on another thread while it reads the recording, one per
// requested thread whatever the number of frames: the files are the same as with contexts made
// inside render_recording.
TEST_F(WithGl, ContextsMadeAheadOnAnotherThreadGiveTheSameFiles) {
  sim::Recording rec = render_test::seated_recording(3);
  rec.scene.views = two_views();
  render::RenderOptions options = small_options();
  options.threads = 2;
  const fs::path inside = output_dir("ahead_inside"), ahead = output_dir("ahead_made");
  render::render_recording(rec, inside, options);
  render::RenderContexts made = render::start_render_contexts(options).get();
  ASSERT_EQ(made.gl.size(), 2u) << made.why_not;
  const render::RenderResult r = render::render_recording(rec, ahead, options, &made);
  EXPECT_FALSE(r.frames_skipped) << r.skip_reason;
  EXPECT_TRUE(made.gl.empty());  // destroyed once the frames are drawn, before any child process
  size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(inside)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), inside);
    EXPECT_EQ(file_bytes(e.path()), file_bytes(ahead / rel)) << rel;
    ++compared;
  }
  EXPECT_EQ(compared, 2u * (3 + 1) + 1);

  // More contexts than frames: the spare ones stay unused.
  rec.snapshots.resize(1);
  rec.scene.views.resize(1);
  options.threads = 3;
  made = render::make_render_contexts(options);
  ASSERT_EQ(made.gl.size(), 3u);
  EXPECT_EQ(render::render_recording(rec, output_dir("ahead_spare"), options, &made).frames_written, 1u);
}

TEST(RenderRecording, NoContextsAreMadeAheadWhenNoFramesAreWanted) {
  render::RenderOptions options = small_options();
  options.frames = options.strips = false;
  const render::RenderContexts none = render::make_render_contexts(options);
  EXPECT_TRUE(none.gl.empty());
  EXPECT_TRUE(none.why_not.empty());
  options = small_options();
  options.use_gl = false;
  EXPECT_TRUE(render::make_render_contexts(options).gl.empty());
}

TEST_F(WithGl, FramesChangeAsTheOccupantMoves) {
  const sim::Recording rec = render_test::seated_recording(3);
  const fs::path out = output_dir("motion");
  render::render_recording(rec, out, small_options());
  const render::Image first = render::read_png(out / "frames" / "side" / "frame_0000.png");
  const render::Image last = render::read_png(out / "frames" / "side" / "frame_0002.png");
  EXPECT_GT(render_test::difference(first, last).fraction_large, 0.01);
}

TEST_F(WithGl, RerenderRemovesStaleFrames) {
  const fs::path out = output_dir("stale");
  render::render_recording(render_test::seated_recording(4), out, small_options());
  ASSERT_TRUE(fs::exists(out / "frames" / "side" / "frame_0003.png"));
  render::render_recording(render_test::seated_recording(2), out, small_options());
  EXPECT_FALSE(fs::exists(out / "frames" / "side" / "frame_0003.png"));
  EXPECT_TRUE(fs::exists(out / "frames" / "side" / "frame_0001.png"));
}

}  // namespace
