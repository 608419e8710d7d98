// ms per frame at 800 x 600 with 4x MSAA, with and without the PNG write, and its stages: for a
// two-occupant, 30-ellipsoid scene (the synthetic seated occupant of tests/render, twice), and
// (BM_Cami*) for issue 5's scene, the CAMI A83-085 sample at a 5 ms print interval.
// Target (docs/performance.md): <= 30 ms a frame including PNG at level 1. BM_CamiGlDraw draws
// the whole frame anew; frames are drawn over the view's static layer (BM_CamiGlDrawOverStaticLayer).
//   LP_NUM_THREADS=0 render_bench [--benchmark_...]
// LP_NUM_THREADS=0 keeps llvmpipe's rasterising on the calling thread, so that the CPU column is
// the whole cost of a frame (as render_recording runs it with a render thread per core).
// SEATSIM_RENDER_BENCH_OUT=dir also writes the frames there.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "render/render_recording.h"
#include "sim/deck/load_deck.h"
#include "sim/solver/build_model.h"
#include "sim/solver/simulate.h"
#include "tests/render/synthetic_scene.h"

namespace {

sim::Recording two_occupants() {
  sim::Recording rec = render_test::seated_recording(11);
  rec.scene.occupants.push_back({"right", "user", 77.0});
  for (auto& snap : rec.snapshots) {
    const size_t n = snap.ellipsoids.size(), nb = snap.bodies.size();
    for (size_t i = 0; i < n; ++i) {
      sim::SnapEllipsoid e = snap.ellipsoids[i];
      e.occupant = 1;
      e.p_WE.y() -= 0.55;
      snap.ellipsoids.push_back(e);
    }
    for (size_t i = 0; i < nb; ++i) {
      sim::SnapBody b = snap.bodies[i];
      b.occupant = 1;
      if (b.parent >= 0) b.parent += static_cast<int>(nb);
      b.p_WBcm.y() -= 0.55, b.p_WJ.y() -= 0.55;
      snap.bodies.push_back(b);
    }
  }
  sim::ViewSpec oblique;
  oblique.name = "oblique";
  oblique.preset = "oblique";
  oblique.perspective = true;
  rec.scene.views = {oblique};
  return rec;
}

struct Fixture {
  sim::Recording rec = two_occupants();
  render::ViewPlan plan = render::plan_view(rec.scene.views[0], rec);
  render::EventScales scales = render::event_scales(rec, render::BeamColouring::Stress);
  render::RenderOptions options;
  std::unique_ptr<render::GlRenderer> gl;
  Fixture() {
    std::string why;
    gl = render::GlRenderer::create(4, &why);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RenderFrame(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.gl) return state.SkipWithError("no GL");
  size_t frame = 0;
  for (auto _ : state) {
    auto px = render::render_frame(*f.gl, f.plan, f.rec, frame, f.scales, f.options);
    benchmark::DoNotOptimize(px.annotated.rgba.data());
    frame = (frame + 1) % f.rec.snapshots.size();
  }
}

// The stages of render_frame, to see where a frame's time goes.
void BM_BuildDrawList(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    auto list = render::frame_draw_list(f.plan, f.rec, 10, f.scales, f.options.style);
    benchmark::DoNotOptimize(list.solid.vertices.data());
  }
}

void BM_GlDraw(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.gl) return state.SkipWithError("no GL");
  const auto list = render::frame_draw_list(f.plan, f.rec, 10, f.scales, f.options.style);
  const auto camera = render::frame_camera(f.plan, f.rec.snapshots[10]);
  for (auto _ : state) {
    auto im = f.gl->draw(list, camera, {255, 255, 255, 255});
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

void BM_Overlay(benchmark::State& state) {
  Fixture& f = fixture();
  const auto camera = render::frame_camera(f.plan, f.rec.snapshots[10]);
  render::Image im(camera.width, camera.height);
  for (auto _ : state) {
    render::draw_overlay(im, render::frame_overlay(f.plan, f.rec, 10, camera, f.scales, "0.1.0"));
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

void BM_RenderFrameAndWritePng(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.gl) return state.SkipWithError("no GL");
  const int level = static_cast<int>(state.range(0));
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "seatsim_render_bench";
  if (const char* out = std::getenv("SEATSIM_RENDER_BENCH_OUT")) dir = out;
  size_t frame = 0;
  for (auto _ : state) {
    auto px = render::render_frame(*f.gl, f.plan, f.rec, frame, f.scales, f.options);
    render::write_png(px.annotated, dir / ("frame_" + std::to_string(frame) + ".png"), level);
    frame = (frame + 1) % f.rec.snapshots.size();
  }
}

// ---- the real scene of issue 5: the CAMI A83-085 sample simulated with a 5 ms print interval ----
// (61 snapshots, docs/performance.md). The simulation (a few seconds) runs once, on first use.

struct CamiFixture {
  sim::Recording rec;
  std::vector<render::ViewPlan> plans;
  render::EventScales scales;
  render::RenderOptions options;
  std::unique_ptr<render::GlRenderer> gl, no_msaa;
  CamiFixture() {
    sim::DeckSpec deck = sim::load_deck(std::string(SEATSIM_SOURCE_DIR) + "/samples/cami-a83-085/deck.yaml");
    deck.output.print_interval = 0.005;
    rec = sim::solver::simulate(sim::solver::build_model(deck));
    for (const char* preset : {"left", "oblique"}) {
      sim::ViewSpec v;
      v.name = v.preset = preset;
      plans.push_back(render::plan_view(v, rec));
    }
    scales = render::event_scales(rec, render::BeamColouring::Stress);
    std::string why;
    gl = render::GlRenderer::create(4, &why);
    no_msaa = render::GlRenderer::create(0, &why);
  }
};

CamiFixture& cami() {
  static CamiFixture f;
  return f;
}

// range(0): the view (0 left, 1 oblique).
void BM_CamiDrawList(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty()) return state.SkipWithError("no snapshots");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  size_t triangles = 0;
  for (auto _ : state) {
    auto list = render::frame_draw_list(plan, f.rec, mid, f.scales, f.options.style);
    triangles = list.solid.triangle_count() + list.opaque.triangle_count() + list.translucent.triangle_count();
    benchmark::DoNotOptimize(list.solid.vertices.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}

// range(0): the view; range(1): 4 (MSAA) or 0 (none: what MSAA costs); range(2): 1 the frame's
// draw list, 0 an empty one (clear, resolve and read-back alone). The whole frame drawn anew, as
// before the static layer (BM_CamiGlDrawOverStaticLayer is how frames are drawn now).
void BM_CamiGlDraw(benchmark::State& state) {
  CamiFixture& f = cami();
  render::GlRenderer* gl = state.range(1) == 4 ? f.gl.get() : f.no_msaa.get();
  if (f.rec.snapshots.empty() || !gl) return state.SkipWithError("no GL");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  render::DrawList list;
  if (state.range(2)) list = render::frame_draw_list(plan, f.rec, mid, f.scales, f.options.style);
  const auto camera = render::frame_camera(plan, f.rec.snapshots[mid]);
  for (auto _ : state) {
    auto im = gl->draw(list, camera, {255, 255, 255, 255});
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

// range(0): the view; range(1): 1 the frame's scene, 0 none (what is left of a frame: the copy
// of the layer's pixels). As render_frame draws: the scene over the view's static layer (the
// grid drawn once; only the rectangle the scene can touch copied, drawn, resolved, read back).
void BM_CamiGlDrawOverStaticLayer(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty() || !f.gl) return state.SkipWithError("no GL");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  render::DrawList list;
  if (state.range(1)) list = render::frame_scene_list(plan, f.rec, mid, f.scales, f.options.style);
  const auto camera = render::frame_camera(plan, f.rec.snapshots[mid]);
  for (auto _ : state) {
    auto im = f.gl->draw(list, camera, {255, 255, 255, 255}, &plan.fixed);
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

// range(0): the view; range(1): which batches of the frame's list are drawn (bit 0 lines, 1 solid,
// 2 two-sided opaque, 3 translucent): what each costs in GL with 4x MSAA.
void BM_CamiGlBatches(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty() || !f.gl) return state.SkipWithError("no GL");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  const render::DrawList all = render::frame_draw_list(plan, f.rec, mid, f.scales, f.options.style);
  const int parts = static_cast<int>(state.range(1));
  render::DrawList list;
  if (parts & 1) list.lines = all.lines;
  if (parts & 2) list.solid = all.solid;
  if (parts & 4) list.opaque = all.opaque;
  if (parts & 8) list.translucent = all.translucent;
  const auto camera = render::frame_camera(plan, f.rec.snapshots[mid]);
  for (auto _ : state) {
    auto im = f.gl->draw(list, camera, {255, 255, 255, 255});
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

void BM_CamiOverlay(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty()) return state.SkipWithError("no snapshots");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  const auto camera = render::frame_camera(plan, f.rec.snapshots[mid]);
  render::Image im(camera.width, camera.height);
  for (auto _ : state) {
    render::draw_overlay(im, render::frame_overlay(plan, f.rec, mid, camera, f.scales, "0.1.0"));
    benchmark::DoNotOptimize(im.rgba.data());
  }
}

void BM_CamiPng(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty() || !f.gl) return state.SkipWithError("no GL");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const size_t mid = f.rec.snapshots.size() / 2;
  const auto px = render::render_frame(*f.gl, plan, f.rec, mid, f.scales, f.options);
  const auto path = std::filesystem::temp_directory_path() / "seatsim_render_bench_cami.png";
  for (auto _ : state) render::write_png(px.annotated, path, f.options.png_compression);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_CamiFrameAndPng(benchmark::State& state) {
  CamiFixture& f = cami();
  if (f.rec.snapshots.empty() || !f.gl) return state.SkipWithError("no GL");
  const auto& plan = f.plans[static_cast<size_t>(state.range(0))];
  const auto path = std::filesystem::temp_directory_path() / "seatsim_render_bench_cami.png";
  size_t frame = 0;
  for (auto _ : state) {
    auto px = render::render_frame(*f.gl, plan, f.rec, frame, f.scales, f.options);
    render::write_png(px.annotated, path, f.options.png_compression);
    frame = (frame + 1) % f.rec.snapshots.size();
  }
}

}  // namespace

BENCHMARK(BM_BuildDrawList)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GlDraw)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Overlay)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RenderFrameAndWritePng)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CamiDrawList)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CamiGlDraw)
    ->Args({0, 4, 1})
    ->Args({1, 4, 1})
    ->Args({0, 0, 1})
    ->Args({0, 4, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_CamiGlDrawOverStaticLayer)->Args({0, 1})->Args({1, 1})->Args({0, 0})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CamiGlBatches)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 4, 8, 15, 7}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_CamiOverlay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CamiPng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CamiFrameAndPng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
