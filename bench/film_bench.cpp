// Issue 20 item 4: a high-speed film of one view, 300 frames (output.film_interval 1 ms over the
// 0.3 s CAMI A83-085 sample) at 800 x 600 with 4x MSAA, drawn, written as PNGs and encoded to
// MP4 and WebM, against drawing the same frames alone. Target (docs/performance.md): <= 10 s
// wall for the whole film on this 2-core machine. One iteration is the whole film; wall time.
//   film_bench [--benchmark_...]
// range(0) of BM_FilmWhole: render threads (1, or 2 = one per core as `run` uses).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/render_recording.h"
#include "render/video.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"
#include "sim/solver/simulate.h"

namespace {

struct FilmFixture {
  sim::Recording rec;
  render::ViewPlan plan;
  render::EventScales scales;
  render::RenderOptions options;
  FilmFixture() {
    sim::DeckSpec deck = sim::load_deck(std::string(SEATSIM_SOURCE_DIR) + "/samples/cami-a83-085/deck.yaml");
    deck.output.film_interval = 0.001;
    rec = sim::solver::simulate(sim::solver::build_model(deck));
    sim::ViewSpec left;
    left.name = left.preset = "left";
    rec.scene.views = {left};
    plan = render::plan_view(left, rec);
    scales = render::event_scales(rec, render::BeamColouring::Stress);
    options.views = {left};
    options.strips = false;
    options.gltf = false;
  }
};

FilmFixture& film() {
  static FilmFixture f;
  return f;
}

// The bare draw: every film frame drawn (scene over the static layer, and the overlay) on one
// context, nothing written.
void BM_FilmDrawOnly(benchmark::State& state) {
  FilmFixture& f = film();
  std::string why;
  auto gl = render::GlRenderer::create(4, &why);
  if (!gl) return state.SkipWithError(why.c_str());
  sim::Recording frames = f.rec;  // drawn as render_recording draws film frames: as the snapshots
  frames.snapshots = f.rec.film_snapshots;
  for (auto _ : state)
    for (size_t k = 0; k < frames.snapshots.size(); ++k) {
      auto px = render::render_frame(*gl, f.plan, frames, k, f.scales, f.options, false);
      benchmark::DoNotOptimize(px.annotated.rgba.data());
    }
  state.counters["frames"] = static_cast<double>(frames.snapshots.size());
}

// The whole film as `run` makes it: render_recording of one view (print frames, film frames,
// MP4 and WebM), no contact sheet or animation.
void BM_FilmWhole(benchmark::State& state) {
  FilmFixture& f = film();
  render::RenderOptions o = f.options;
  o.threads = static_cast<int>(state.range(0));
  const auto out = std::filesystem::temp_directory_path() / "seatsim_film_bench";
  size_t film_frames = 0;
  for (auto _ : state) {
    const render::RenderResult r = render::render_recording(f.rec, out, o);
    if (!r.warnings.empty() || r.views.empty()) return state.SkipWithError(render::describe(r).c_str());
    film_frames = r.views[0].film_frames_written;
  }
  state.counters["film_frames"] = static_cast<double>(film_frames);
}

// One encode of the film frames BM_FilmWhole left: range(0) 0 MP4 (H.264), 1 WebM (VP9).
void BM_FilmEncode(benchmark::State& state) {
  const auto ffmpeg = render::find_ffmpeg();
  if (!ffmpeg) return state.SkipWithError("no ffmpeg");
  const auto frames = std::filesystem::temp_directory_path() / "seatsim_film_bench" / "frames" / "left" / "film";
  if (!std::filesystem::exists(frames / "frame_0000.png")) return state.SkipWithError("run BM_FilmWhole first");
  const auto codec = state.range(0) ? render::VideoCodec::Vp9Webm : render::VideoCodec::H264Mp4;
  const auto out = frames.parent_path() / (std::string("encode_bench.") + render::video_extension(codec));
  for (auto _ : state)
    if (const std::string err = render::encode_video(*ffmpeg, frames, out, 1000.0, codec); !err.empty())
      return state.SkipWithError(err.c_str());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(out));
}

}  // namespace

BENCHMARK(BM_FilmDrawOnly)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FilmWhole)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FilmEncode)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
