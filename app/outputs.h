#pragma once
// What every command that ends with an output directory does with a Recording: draw the frames
// and the animation, then the report, summary.json and junit.xml (render/ and report/).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/output_folder.h"
#include "app/stage_timings.h"
#include "render/render_recording.h"
#include "sim/core/recording.h"
#include "sim/core/view.h"

namespace app {

struct OutputOptions {
  bool frames = true;
  bool animation = true;
  bool report = true;
  int threads = 0;                       // render threads (0: one per core)
  std::vector<sim::ViewSpec> views;      // override the recorded views
  std::optional<int> width, height;      // override frame sizes
  bool quiet = false;
  StageTimings* timings = nullptr;       // the products' wall times are added here when not null
};

// What render/ is asked for by these options.
render::RenderOptions render_options(const OutputOptions& options);

// Renders and reports into `out`; prints one line per product unless quiet. `contexts`: GL
// contexts made ahead by render::make_render_contexts(render_options(options)), or nullptr.
// An interrupt (app/interrupt.h) stops the frames and writes summary.json and junit.xml only,
// saying so. Then finishes the folder (manifest.json).
void write_products(const sim::Recording& rec, const OutputFolder& out, const OutputOptions& options,
                    render::RenderContexts* contexts = nullptr);

// What a run stopped by an interrupt (rec.facts.interrupted) writes besides its recording:
// summary.json and junit.xml with completed: false and why; then finishes the folder.
void write_interrupted(const sim::Recording& rec, const OutputFolder& out);

// The model's warnings on stderr, the first five in full and then how many more summary.json lists.
void print_warnings(const std::vector<sim::ModelWarning>& warnings);
// Every rupture of the seat, one line each (they are few, and each changes the run).
void print_ruptures(const sim::StructureResult& structure);

// Number of failed verdicts of a Recording: criteria with a limit and requirements (sim/core/verdict.h).
int failed_criteria(const sim::Recording& rec);

}  // namespace app
