// Tests render/video.cpp through render_recording: each view's MP4 (H.264) and WebM (VP9) as
// ffprobe reads them (codec, frame count, duration), byte-identical for a rerun and another
// thread count, and the note when no ffmpeg is found. ffmpeg is a required dependency
// (scripts/install-deps.sh): without it these tests fail, they do not skip.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "image_checks.h"
#include "render/render_recording.h"
#include "render/video.h"
#include "synthetic_scene.h"

namespace {

namespace fs = std::filesystem;
using render_test::file_bytes;
using render_test::output_dir;

constexpr int kFrames = 31;  // a 0.03 s event at 1 ms frames

render::RenderOptions film_options(int threads) {
  render::RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.threads = threads;
  o.strips = false;
  o.gltf = false;
  o.video_fps = 25.0;
  return o;
}

// ffprobe's "key=value" lines for the first video stream and the container.
std::string probe(const fs::path& video) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,pix_fmt,nb_read_frames:format=duration -of default=nw=1 '" +
                          video.string() + "' 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

std::string value_of(const std::string& probed, const std::string& key) {
  const size_t at = probed.find(key + "=");
  if (at == std::string::npos) return {};
  const size_t start = at + key.size() + 1;
  return probed.substr(start, probed.find('\n', start) - start);
}

void require_ffmpeg() {
  ASSERT_TRUE(render::find_ffmpeg().has_value())
      << "ffmpeg is not on PATH: it is a required dependency, run scripts/install-deps.sh as root";
}

TEST(Video, EachViewHasAnMp4AndAWebmThatFfprobeReads) {
  require_ffmpeg();
  const sim::Recording rec = render_test::seated_recording(kFrames);
  const fs::path out = output_dir("video_probe");
  const render::RenderResult r = render::render_recording(rec, out, film_options(1));
  ASSERT_TRUE(r.warnings.empty()) << render::describe(r);
  EXPECT_TRUE(r.video_note.empty());
  ASSERT_EQ(r.views.size(), 1u);
  ASSERT_EQ(r.views[0].videos.size(), 2u);
  const struct { const char* ext; const char* codec; } expected[] = {{"mp4", "h264"}, {"webm", "vp9"}};
  for (const auto& e : expected) {
    const fs::path file = r.views[0].folder / (r.views[0].name + "." + e.ext);
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string p = probe(file);
    EXPECT_EQ(value_of(p, "codec_name"), e.codec) << p;
    EXPECT_EQ(value_of(p, "pix_fmt"), "yuv420p") << p;
    EXPECT_EQ(value_of(p, "nb_read_frames"), std::to_string(kFrames)) << p;
    // 31 frames at 25 a second; the container may round to its time base.
    EXPECT_NEAR(std::atof(value_of(p, "duration").c_str()), kFrames / 25.0, 0.05) << p;
  }
}

TEST(Video, BytesAreTheSameForARerunAndAnyThreadCount) {
  require_ffmpeg();
  const sim::Recording rec = render_test::seated_recording(kFrames);
  const fs::path a = output_dir("video_threads_1"), b = output_dir("video_threads_1_again"),
                 c = output_dir("video_threads_2");
  const render::RenderResult ra = render::render_recording(rec, a, film_options(1));
  render::render_recording(rec, b, film_options(1));
  render::render_recording(rec, c, film_options(2));
  ASSERT_EQ(ra.views.size(), 1u);
  for (const char* ext : {"mp4", "webm"}) {
    const fs::path rel = fs::path("frames") / ra.views[0].name / (ra.views[0].name + "." + ext);
    const std::string bytes = file_bytes(a / rel);
    ASSERT_GT(bytes.size(), 1000u) << rel;
    EXPECT_TRUE(bytes == file_bytes(b / rel)) << rel << " differs between two runs";
    EXPECT_TRUE(bytes == file_bytes(c / rel)) << rel << " differs between 1 and 2 threads";
  }
}

// A 0.05 s event: print snapshots every 10 ms, film snapshots every 1 ms (output.film_interval).
sim::Recording film_recording(double time_scale) {
  sim::Recording rec = render_test::seated_recording(6);
  for (size_t k = 0; k < rec.snapshots.size(); ++k) rec.snapshots[k] = render_test::seated_snapshot(0.01 * k, 0.0);
  for (int k = 0; k <= 50; ++k) rec.film_snapshots.push_back(render_test::seated_snapshot(0.001 * k, 0.0));
  rec.scene.film_interval = 0.001;
  rec.scene.animation_time_scale = time_scale;
  rec.scene.strip_times = {0.0, 0.02, 0.05};
  return rec;
}

size_t pngs_in(const fs::path& folder) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().extension() == ".png";
  return n;
}

// The films are of the 51 film frames, in real time times the animation's time scale; the print
// frames and the contact sheet stay as they were.
TEST(Video, FilmSnapshotsMakeTheFilmsAtTheirOwnSpacing) {
  require_ffmpeg();
  for (const double scale : {1.0, 10.0}) {
    const fs::path out = output_dir("video_film_interval_" + std::to_string(static_cast<int>(scale)));
    render::RenderOptions o = film_options(1);
    o.strips = true;
    const render::RenderResult r = render::render_recording(film_recording(scale), out, o);
    ASSERT_TRUE(r.warnings.empty()) << render::describe(r);
    ASSERT_EQ(r.views.size(), 1u);
    const render::ViewResult& v = r.views[0];
    EXPECT_EQ(v.frames_written, 6u);
    EXPECT_EQ(v.film_frames_written, 51u);
    EXPECT_EQ(pngs_in(v.folder / "film"), 51u);
    EXPECT_EQ(pngs_in(v.folder), 7u) << "six print frames and the contact sheet";
    ASSERT_EQ(v.videos.size(), 2u);
    for (const fs::path& file : v.videos) {
      const std::string p = probe(file);
      EXPECT_EQ(value_of(p, "nb_read_frames"), "51") << file << "\n" << p;
      // 51 frames 1 ms apart, played `scale` times slower: 51 ms x scale.
      EXPECT_NEAR(std::atof(value_of(p, "duration").c_str()), 0.051 * scale, 0.002 * scale) << file << "\n" << p;
    }
  }
}

TEST(Video, FilmFramesAndFilmsAreTheSameForARerunAndAnyThreadCount) {
  require_ffmpeg();
  const sim::Recording rec = film_recording(1.0);
  const fs::path a = output_dir("video_film_1"), b = output_dir("video_film_1_again"), c = output_dir("video_film_2");
  const render::RenderResult ra = render::render_recording(rec, a, film_options(1));
  render::render_recording(rec, b, film_options(1));
  render::render_recording(rec, c, film_options(2));
  ASSERT_EQ(ra.views.size(), 1u);
  const fs::path view = fs::path("frames") / ra.views[0].name;
  for (const fs::path rel : {view / "film" / "frame_0000.png", view / "film" / "frame_0050.png",
                             view / (ra.views[0].name + ".mp4"), view / (ra.views[0].name + ".webm")}) {
    const std::string bytes = file_bytes(a / rel);
    ASSERT_GT(bytes.size(), 1000u) << rel;
    EXPECT_TRUE(bytes == file_bytes(b / rel)) << rel << " differs between two runs";
    EXPECT_TRUE(bytes == file_bytes(c / rel)) << rel << " differs between 1 and 2 threads";
  }
}

TEST(Video, WithoutFfmpegTheResultSaysSo) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved ? saved : "";
  const fs::path empty = output_dir("video_no_ffmpeg_path");
  setenv("PATH", empty.c_str(), 1);
  const sim::Recording rec = render_test::seated_recording(3);
  const render::RenderResult r = render::render_recording(rec, output_dir("video_no_ffmpeg"), film_options(1));
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.video_note, render::no_ffmpeg_note());
  EXPECT_NE(render::describe(r).find("ffmpeg was not found"), std::string::npos) << render::describe(r);
  ASSERT_EQ(r.views.size(), 1u);
  EXPECT_TRUE(r.views[0].videos.empty());
  EXPECT_EQ(r.views[0].frames_written, 3u);
}

}  // namespace
