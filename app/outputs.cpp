#include "app/outputs.h"

#include <malloc.h>

#include <chrono>
#include <iostream>

#include "app/interrupt.h"
#include "app/minimum_pulse.h"
#include "report/report.h"
#include "seatsim/version.h"
#include "sim/core/number_text.h"

namespace app {

render::RenderOptions render_options(const OutputOptions& o) {
  render::RenderOptions ro;
  ro.threads = o.threads;
  ro.views = o.views;
  ro.width = o.width;
  ro.height = o.height;
  ro.frames = o.frames;
  ro.strips = o.frames;
  ro.gltf = o.animation;
  ro.program_version = seatsim::kVersion;
  return ro;
}

namespace {

// A frame's buffers (image, Cairo surface, zlib state: 0.3-2 MB each, at 800 x 600) are freed
// after every frame. By default glibc hands blocks that large back to the kernel and the next frame
// faults them in again: 70,000 page faults and 0.3 s of system time for the 122 CAMI frames.
// Kept in the heap it is 32,000 and 0.1 s (docs/performance.md). The process holds a few frames'
// worth of memory more.
void keep_freed_frame_buffers() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest; bigger blocks are still mapped
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace

void write_products(const sim::Recording& rec, const OutputFolder& out, const OutputOptions& o,
                    render::RenderContexts* contexts) {
  keep_freed_frame_buffers();
  render::RenderOptions ro = render_options(o);
  ro.stop_requested = interrupt_requested;
  const render::RenderResult rr = render::render_recording(rec, out.path(), ro, contexts);
  if (rr.stopped || interrupt_requested()) {
    sim::Recording stopped = rec;
    stopped.facts.interrupted = true;
    stopped.facts.interruption = interrupt_signal_name() + ": stopped while drawing the frames (the solve had completed)";
    return write_interrupted(stopped, out);
  }
  if (!o.quiet) std::cerr << "seatsim: " << render::describe(rr) << "\n";
  if (o.timings) {
    o.timings->add("animation.glb", rr.gltf_seconds);
    o.timings->add("frames", rr.frames_seconds);
    o.timings->add("films", rr.films_seconds);
  }
  const auto report_start = std::chrono::steady_clock::now();
  if (o.report) {
    report::ReportOptions po;
    po.frames = report::frames_from_files(out.path(), out.written_files());
    if (rr.frames_skipped) po.frames_skipped_reason = rr.skip_reason;
    po.video_note = rr.video_note;
    po.minimum_pulse = minimum_pulse(rec);
    report::write_report(rec, out.path(), po);
    if (!o.quiet) std::cerr << "seatsim: wrote " << (out.path() / "report.html").string() << ", report.pdf, summary.json, junit.xml\n";
  } else {
    report::write_summary(rec, out.path());  // the verdicts are written with or without the report
  }
  if (o.timings) o.timings->add("report", seconds_since(report_start));
  out.finish();
}

void write_interrupted(const sim::Recording& rec, const OutputFolder& out) {
  report::write_summary(rec, out.path());
  out.finish();
  std::cerr << "seatsim: " << rec.facts.interruption << "; kept what was computed in " << out.path().string()
            << " (summary.json says completed: false)\n";
}

void print_warnings(const std::vector<sim::ModelWarning>& warnings) {
  constexpr size_t kShown = 5;
  for (size_t i = 0; i < warnings.size() && i < kShown; ++i) std::cerr << "seatsim: warning: " << warnings[i].message << "\n";
  if (warnings.size() > kShown)
    std::cerr << "seatsim: warning: ... and " << warnings.size() - kShown << " more warnings (summary.json \"warnings\")\n";
}

void print_ruptures(const sim::StructureResult& structure) {
  for (const sim::RuptureEvent& e : structure.ruptures)
    std::cerr << "seatsim: rupture: element " << e.element << " broke at end " << e.end << " at t = "
              << sim::number_text(e.time, 5) << " s (" << e.cause << " " << sim::number_text(e.value, 4) << " " << e.unit
              << " reached " << sim::number_text(e.limit, 4) << " " << e.unit << ")\n";
}

int failed_criteria(const sim::Recording& rec) { return sim::count_verdicts(sim::all_verdicts(rec)).failed; }

}  // namespace app
