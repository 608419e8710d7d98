#include "app/outputs.h"

#include <iostream>

#include "app/minimum_pulse.h"
#include "report/report.h"
#include "seatsim/version.h"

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

void write_products(const sim::Recording& rec, const std::filesystem::path& out_dir, const OutputOptions& o,
                    render::RenderContexts* contexts) {
  const render::RenderResult rr = render::render_recording(rec, out_dir, render_options(o), contexts);
  if (!o.quiet) std::cerr << "seatsim: " << render::describe(rr) << "\n";
  if (!o.report) return;
  report::ReportOptions po;
  po.frames = report::find_frames(out_dir / "frames");
  if (rr.frames_skipped) po.frames_skipped_reason = rr.skip_reason;
  po.minimum_pulse = minimum_pulse(rec);
  report::write_report(rec, out_dir, po);
  if (!o.quiet) std::cerr << "seatsim: wrote " << (out_dir / "report.html").string() << ", report.pdf, summary.json, junit.xml\n";
}

int failed_criteria(const sim::Recording& rec) {
  int failed = 0;
  for (const sim::CriterionResult& c : rec.criteria) failed += !c.pass();
  return failed;
}

}  // namespace app
