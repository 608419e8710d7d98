#include "render/render_recording.h"

#include "sim/core/file_name.h"
#include "sim/core/seconds_since.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <set>
#include <stdexcept>
#include <thread>

#include "render/contact_sheet.h"
#include "render/gltf_export.h"
#include "render/palette.h"
#include "render/video.h"
#include "seatsim/version.h"
#include "sim/core/display_text.h"

namespace render {

namespace {

std::string frame_file_name(size_t frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.png", frame);
  return buf;
}

// Frames of an earlier render that this one will not overwrite would be taken for its own.
void remove_old_frames(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> old;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") old.push_back(entry.path());
  }
  for (const auto& p : old) std::filesystem::remove(p, ec);
}

int requested_threads(const RenderOptions& options) {
  return options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int thread_count(const RenderOptions& options, size_t tasks) {
  return static_cast<int>(std::min<size_t>(static_cast<size_t>(requested_threads(options)), std::max<size_t>(tasks, 1)));
}

// llvmpipe gives every context its own rasteriser threads, one per core unless LP_NUM_THREADS
// says otherwise, read once when the first context of the process is made. With a render thread
// per core already busy they only add hand-offs: measured on the CAMI A83-085 frames, 0 (raster
// on the calling thread) costs 5-10 % less CPU (docs/rendering.md). A user's setting is kept.
void prefer_inline_rasteriser(int render_threads) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (static_cast<unsigned>(render_threads) >= cores) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
}

struct Task {
  size_t view;
  size_t frame;
  bool film = false;  // a frame of Recording::film_snapshots, for the films only
};

// The recording the film frames are drawn from: the scene and structure of `rec`, its film
// snapshots as the snapshots (so the traces follow the film's finer spacing). The views' plans
// and the colour scales stay those of the print snapshots: a film frame at a print time is drawn
// as the print frame is.
sim::Recording film_recording(const sim::Recording& rec) {
  sim::Recording film;
  film.scene = rec.scene;
  film.structure = rec.structure;
  film.snapshots = rec.film_snapshots;
  return film;
}

// Frames a second of the films: the print frames at options.video_fps (slow motion by their
// spacing); film frames in real time times output.animation_time_scale, so that a film lasts
// t_end x the time scale.
double film_fps(const sim::Recording& rec, const RenderOptions& options) {
  if (rec.film_snapshots.empty() || rec.scene.film_interval <= 0.0) return options.video_fps;
  return 1.0 / (rec.scene.film_interval * rec.scene.animation_time_scale);
}

// Where a view's film is made from: frames/<view>/film with film snapshots, else frames/<view>.
std::filesystem::path film_frames_folder(const std::filesystem::path& view_folder, bool film) {
  return film ? view_folder / "film" : view_folder;
}

// n contexts, or none and why not.
RenderContexts create_contexts(int n, int msaa_samples) {
  prefer_inline_rasteriser(n);  // a no-op when set already (start_render_contexts)
  RenderContexts made;
  for (int t = 0; t < n; ++t) {
    auto gl = GlRenderer::create(msaa_samples, &made.why_not);
    if (!gl) {
      made.gl.clear();
      return made;
    }
    made.gl.push_back(std::move(gl));
  }
  return made;
}

// Each view's MP4 and WebM from its frame PNGs; without ffmpeg, a note (stderr and the report).
// The encodes run side by side, one a core: each ffmpeg is one thread (video.cpp), so its bytes
// do not depend on how many run at once, and the results are gathered in a fixed order.
void encode_videos(RenderResult& result, double fps, bool film, int threads) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) {
    result.video_note = no_ffmpeg_note();
    result.warnings.push_back(result.video_note);
    return;
  }
  struct Encode {
    ViewResult* view;
    VideoCodec codec;
    std::filesystem::path file;
    std::string error;
  };
  std::vector<Encode> encodes;
  for (auto& vr : result.views)
    for (const VideoCodec codec : {VideoCodec::H264Mp4, VideoCodec::Vp9Webm})
      encodes.push_back({&vr, codec, vr.folder / (vr.name + "." + video_extension(codec)), {}});
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < encodes.size();)
      encodes[i].error = encode_video(*ffmpeg, film_frames_folder(encodes[i].view->folder, film), encodes[i].file, fps,
                                      encodes[i].codec);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(encodes.size())); ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  for (const Encode& e : encodes)
    if (e.error.empty()) e.view->videos.push_back(e.file);
    else result.warnings.push_back(e.error);
}

}  // namespace

RenderContexts make_render_contexts(const RenderOptions& options) {
  if ((!options.frames && !options.strips) || !options.use_gl || !gl_compiled_in()) return {};
  RenderContexts made = create_contexts(requested_threads(options), options.msaa_samples);
  // Prepared side by side, one thread a context (a context is used by one thread at a time).
  const sim::ViewSpec default_view;
  const int width = options.width.value_or(default_view.width), height = options.height.value_or(default_view.height_px);
  std::vector<std::exception_ptr> errors(made.gl.size());
  std::vector<std::thread> preparing;
  for (size_t t = 0; t < made.gl.size(); ++t)
    preparing.emplace_back([&, t] {
      try {
        made.gl[t]->prepare(width, height);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (auto& th : preparing) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return made;
}

std::future<RenderContexts> start_render_contexts(const RenderOptions& options) {
  if ((options.frames || options.strips) && options.use_gl && gl_compiled_in())
    prefer_inline_rasteriser(requested_threads(options));
  return std::async(std::launch::async, [options] { return make_render_contexts(options); });
}

std::vector<sim::ViewSpec> resolve_views(const sim::Recording& rec, const RenderOptions& options) {
  std::vector<sim::ViewSpec> views = !options.views.empty() ? options.views : rec.scene.views;
  if (views.empty()) views.push_back(sim::ViewSpec{});  // "side": orthographic, from the left
  std::set<std::string> names;
  for (auto& v : views) {
    // The name is a folder name: frames/<name>/ (a deck's names are checked when it is loaded,
    // a `render --view` name here).
    if (const auto problem = sim::name_problem(v.name))
      throw std::invalid_argument("a view name is a folder name of letters, digits, '_', '-', '+' or '.', but " + *problem);
    if (options.width) v.width = *options.width;
    if (options.height) v.height_px = *options.height;
    if (!names.insert(v.name).second) throw std::invalid_argument("two views are named '" + v.name + "'");
  }
  return views;
}

std::string describe(const RenderResult& r) {
  std::string s;
  if (r.frames_skipped) s = r.skip_reason;
  else {
    s = "rendered " + std::to_string(r.frames_written) + " frames in " + std::to_string(r.views.size()) + " view(s)";
    for (const auto& v : r.views) s += (&v == &r.views.front() ? ": " : ", ") + v.name;
    if (!r.renderer.empty()) s += " (" + r.renderer + ")";
    if (!r.views.empty() && r.views.front().film_frames_written > 0)
      s += ", and " + std::to_string(r.views.front().film_frames_written) + " film frames a view";
  }
  if (!r.gltf.empty()) s += "; wrote " + r.gltf.filename().string();
  for (const auto& w : r.warnings) s += "; warning: " + w;
  return s;
}

std::string frame_skip_reason(const sim::Recording& rec, const RenderOptions& options, bool gl_compiled) {
  if (!options.frames && !options.strips) return "frames and contact sheets not requested";
  if (!gl_compiled) return "frames skipped: seatsim was built without OSMesa (SEATSIM_HAVE_OSMESA undefined)";
  if (!options.use_gl) return "frames skipped: GL rendering switched off";
  if (rec.snapshots.empty()) return "frames skipped: the recording has no snapshots";
  return {};
}

FramePixels render_frame(GlRenderer& gl, const ViewPlan& plan, const sim::Recording& rec, size_t frame,
                         const EventScales& scales, const RenderOptions& options, bool keep_scene) {
  const Camera camera = frame_camera(plan, rec.snapshots.at(frame));
  FramePixels px;
  // The grid comes from the view's static layer, drawn once per context (GlRenderer::draw).
  px.annotated = gl.draw(frame_scene_list(plan, rec, frame, scales, options.style), camera, kBackground, &plan.fixed);
  if (keep_scene) px.scene = px.annotated;
  const std::string version = options.program_version.empty() ? seatsim::kVersion : options.program_version;
  draw_overlay(px.annotated, frame_overlay(plan, rec, frame, camera, scales, version));
  return px;
}

RenderResult render_recording(const sim::Recording& rec, const std::filesystem::path& out_dir,
                              const RenderOptions& options, RenderContexts* ready) {
  RenderResult result;
  // The animation holds the occupants, surfaces, meshes, seat beams and belts: a seat-only run
  // has its beams in it.
  const auto has_parts = [](const sim::Snapshot& s) {
    return !s.ellipsoids.empty() || !s.surfaces.empty() || !s.meshes.empty() || !s.beams.empty() || !s.belts.empty();
  };
  const bool animated = !rec.snapshots.empty() && has_parts(rec.snapshots.front());
  if (options.gltf && animated) {
    result.gltf = out_dir / "animation.glb";
    const auto start = std::chrono::steady_clock::now();
    write_gltf_animation(rec, result.gltf);
    result.gltf_seconds = sim::seconds_since(start);
  }
  result.skip_reason = frame_skip_reason(rec, options, gl_compiled_in());
  if (!result.skip_reason.empty()) {
    result.frames_skipped = true;
    return result;
  }

  const auto frames_start = std::chrono::steady_clock::now();
  // Plans first (they throw on a bad view before any file is written).
  const std::vector<sim::ViewSpec> specs = resolve_views(rec, options);
  std::vector<ViewPlan> plans;
  for (const auto& s : specs) plans.push_back(plan_view(s, rec));
  const EventScales scales = event_scales(rec, options.beam_colouring);
  const size_t n_frames = rec.snapshots.size();
  const std::vector<size_t> strip = strip_frames(rec);

  const bool film = !rec.film_snapshots.empty();
  const sim::Recording film_rec = film ? film_recording(rec) : sim::Recording{};
  std::vector<Task> tasks;
  for (size_t v = 0; v < plans.size(); ++v) {
    for (size_t f = 0; f < n_frames; ++f) tasks.push_back({v, f});
    if (film && options.frames)
      for (size_t f = 0; f < film_rec.snapshots.size(); ++f) tasks.push_back({v, f, true});
  }

  // Contexts made here or by the caller, used on the workers (a context may move between threads).
  const bool given = ready && (!ready->gl.empty() || !ready->why_not.empty());
  RenderContexts made;
  if (!given) made = create_contexts(thread_count(options, tasks.size()), options.msaa_samples);
  RenderContexts& available = given ? *ready : made;
  if (available.gl.empty()) {
    result.frames_skipped = true;
    result.skip_reason = "frames skipped: " + available.why_not;
    return result;
  }
  std::vector<std::unique_ptr<GlRenderer>>& contexts = available.gl;
  const int n_threads = static_cast<int>(std::min<size_t>(contexts.size(), std::max<size_t>(tasks.size(), 1)));
  result.renderer = contexts.front()->renderer_name();

  for (const auto& p : plans) {
    const auto folder = out_dir / "frames" / p.spec.name;
    std::filesystem::create_directories(folder);
    if (film && options.frames) std::filesystem::create_directories(film_frames_folder(folder, true));
    if (options.frames) remove_old_frames(folder), remove_old_frames(film_frames_folder(folder, true));
    result.views.push_back({p.spec.name, 0, folder, {}, {}});
  }

  // Frames of the contact sheets, kept as drawn; each slot is written by exactly one task.
  std::vector<std::vector<Image>> kept(plans.size(), std::vector<Image>(n_frames));
  std::vector<char> keep(n_frames, 0);
  for (size_t f : strip) keep[f] = 1;

  // Task i goes to thread i mod n: a fixed assignment, and every frame depends only on its task.
  std::vector<std::exception_ptr> errors(n_threads);
  auto work = [&](int t) {
    try {
      for (size_t i = static_cast<size_t>(t); i < tasks.size(); i += static_cast<size_t>(n_threads)) {
        if (options.stop_requested && options.stop_requested()) return;
        const Task& task = tasks[i];
        const ViewPlan& plan = plans[task.view];
        if (task.film) {
          const FramePixels px = render_frame(*contexts[t], plan, film_rec, task.frame, scales, options, false);
          write_png(px.annotated, film_frames_folder(result.views[task.view].folder, true) / frame_file_name(task.frame),
                    options.png_compression);
          continue;
        }
        if (!options.frames && !keep[task.frame]) continue;
        FramePixels px = render_frame(*contexts[t], plan, rec, task.frame, scales, options, keep[task.frame] != 0);
        if (options.frames)
          write_png(px.annotated, out_dir / "frames" / plan.spec.name / frame_file_name(task.frame), options.png_compression);
        if (keep[task.frame]) kept[task.view][task.frame] = std::move(px.scene);
      }
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  contexts.clear();  // GL done before any child process is started
  if (options.stop_requested && options.stop_requested()) {
    result.stopped = true;
    return result;
  }

  for (size_t v = 0; v < plans.size(); ++v) {
    ViewResult& vr = result.views[v];
    if (options.frames) vr.frames_written = n_frames, result.frames_written += n_frames;
    if (options.frames && film) vr.film_frames_written = film_rec.snapshots.size();
    if (options.strips && !strip.empty()) {
      std::vector<Image> cells;
      std::vector<double> times;
      for (size_t f : strip) cells.push_back(kept[v][f]), times.push_back(rec.snapshots[f].time);
      std::string view_name = plans[v].spec.name;
      for (char& ch : view_name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      std::string heading = "SEATSIM  VIEW: " + view_name;
      if (!rec.scene.title.empty()) heading += "  /  " + sim::shorten_for_display(rec.scene.title);
      vr.strip = vr.folder / "strip.png";
      write_png(contact_sheet(cells, times, heading), vr.strip, options.png_compression);
    }
  }

  result.frames_seconds = sim::seconds_since(frames_start);
  const auto films_start = std::chrono::steady_clock::now();
  if (options.video && options.frames) encode_videos(result, film_fps(rec, options), film, requested_threads(options));
  result.films_seconds = sim::seconds_since(films_start);
  return result;
}

}  // namespace render
