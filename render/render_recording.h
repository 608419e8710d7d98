#pragma once
// The entry point the CLI calls: Recording -> frames/<view>/frame_NNNN.png per print interval,
// frames/<view>/strip.png, frames/<view>/<view>.mp4 and .webm (ffmpeg), animation.glb. With film
// snapshots (output.film_interval) the films are of frames/<view>/film/frame_NNNN.png instead.
// A pure function of (Recording, options): same input, byte-identical files, any thread count.
#include <filesystem>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "render/event_scales.h"
#include "render/frame.h"
#include "render/gl_renderer.h"
#include "render/scene_builder.h"
#include "sim/core/recording.h"

namespace render {

struct RenderOptions {
  int threads = 1;                   // render threads, one GL context each; 0 = one per core
  std::vector<sim::ViewSpec> views;  // replaces SceneInfo::views when not empty
  std::optional<int> width;          // px, overrides every view's width
  std::optional<int> height;         // px, overrides every view's height
  int msaa_samples = 4;              // 0/1 none, 2 or 4
  int png_compression = 1;           // zlib level 0..9 (1: see docs/rendering.md)
  bool frames = true;                // frame PNGs
  bool strips = true;                // contact sheets
  bool gltf = true;                  // animation.glb (needs no GL)
  bool video = true;                 // an MP4 and a WebM per view (ffmpeg on PATH; else a note)
  double video_fps = 25.0;           // frames a second of films of the print frames (docs/rendering.md);
                                     // films of film snapshots play at 1 / (film_interval x time scale)
  bool use_gl = true;                // false: skip frames as a build without OSMesa would
  BeamColouring beam_colouring = BeamColouring::Auto;
  SceneStyle style;
  std::string program_version;       // empty: this build's seatsim::kVersion
  std::function<bool()> stop_requested;  // polled before each frame: true stops the rendering there
};

struct ViewResult {
  std::string name;
  size_t frames_written = 0;
  std::filesystem::path folder;  // frames/<view>
  std::filesystem::path strip;   // empty when not written
  std::vector<std::filesystem::path> videos;  // <view>.mp4, <view>.webm as written
  size_t film_frames_written = 0;  // frames/<view>/film/frame_NNNN.png (film snapshots only)
};

struct RenderResult {
  bool frames_skipped = false;
  std::string skip_reason;             // why, when frames_skipped: for the CLI to print
  size_t frames_written = 0;           // over all views
  std::vector<ViewResult> views;
  std::filesystem::path gltf;          // empty when not written
  std::string renderer;                // GL_RENDERER of the contexts used
  std::vector<std::string> warnings;   // e.g. an ffmpeg failure; the frames are still good
  std::string video_note;              // why no video was written though frames were (no ffmpeg)
  bool stopped = false;                // RenderOptions::stop_requested stopped it: no strips, no video
  // Wall time of each product (steady_clock), for `seatsim run --timings`; never written to a file.
  double gltf_seconds = 0.0;           // animation.glb
  double frames_seconds = 0.0;         // frame PNGs and contact sheets (GL contexts made here included)
  double films_seconds = 0.0;          // the MP4 and WebM of each view
};

// The views to draw: options.views, else SceneInfo::views, else one orthographic "left" view;
// size overrides applied. Throws std::invalid_argument on two views with one name or a name
// that is not a plain folder name (letters, digits, '_', '-', '.').
std::vector<sim::ViewSpec> resolve_views(const sim::Recording& rec, const RenderOptions& options);

// Why no frames will be drawn, or an empty string when they will. Separate from GL so the
// decision is testable in every build.
std::string frame_skip_reason(const sim::Recording& rec, const RenderOptions& options, bool gl_compiled);

// One frame as drawn (before the overlay; empty unless `keep_scene`) and as written (after it).
struct FramePixels {
  Image scene;
  Image annotated;
};
FramePixels render_frame(GlRenderer& gl, const ViewPlan& plan, const sim::Recording& rec, size_t frame,
                         const EventScales& scales, const RenderOptions& options, bool keep_scene = true);

// One line for the CLI: "rendered 22 frames in 2 view(s): left, oblique (llvmpipe ...); wrote
// animation.glb", or the skip reason, plus any warnings.
std::string describe(const RenderResult& result);

// GL contexts made before the Recording is at hand, so that a caller can make them (about 150 ms
// of CPU each at 800 x 600, llvmpipe's one-time work included) on another thread while it reads
// the recording.
struct RenderContexts {
  std::vector<std::unique_ptr<GlRenderer>> gl;  // one per render thread
  std::string why_not;                          // why none could be made (frames are then skipped)
};

// The contexts render_recording would make for `options`: one per render thread (threads resolved
// as render_recording does, before the number of frames is known), each prepared
// (GlRenderer::prepare) for frames of options.width x options.height, or ViewSpec's default
// 800 x 600 where not set: frames of another size pay llvmpipe's first frame of a size again.
// None, and no why_not, when no frames are wanted or this build has no GL: render_recording then
// decides as without them.
RenderContexts make_render_contexts(const RenderOptions& options);

// make_render_contexts on a new thread. The environment variable llvmpipe reads (LP_NUM_THREADS,
// see render_recording.cpp) is set first, on the calling thread, so that no other thread of the
// caller's can be reading the environment while it changes.
std::future<RenderContexts> start_render_contexts(const RenderOptions& options);

// `contexts`: made by make_render_contexts for these options, or nullptr to make them here.
// Contexts beyond the render threads needed are left unused.
RenderResult render_recording(const sim::Recording& rec, const std::filesystem::path& out_dir,
                              const RenderOptions& options = {}, RenderContexts* contexts = nullptr);

}  // namespace render
