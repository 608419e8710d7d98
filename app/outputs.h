#pragma once
// What every command that ends with an output directory does with a Recording: draw the frames
// and the animation, then the report, summary.json and junit.xml (render/ and report/).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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
};

// What render/ is asked for by these options.
render::RenderOptions render_options(const OutputOptions& options);

// Renders and reports into out_dir; prints one line per product unless quiet. `contexts`: GL
// contexts made ahead by render::make_render_contexts(render_options(options)), or nullptr.
void write_products(const sim::Recording& rec, const std::filesystem::path& out_dir, const OutputOptions& options,
                    render::RenderContexts* contexts = nullptr);

// Number of failed criteria of a Recording.
int failed_criteria(const sim::Recording& rec);

}  // namespace app
