// seatsim render OUT: draw frames again from a finished run's recorded snapshots.
#include <iostream>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/outputs.h"
#include "sim/io/recording_io.h"

namespace app {
namespace {

// animation.glb is a function of recording.json alone: one written after it is kept.
bool animation_up_to_date(const std::filesystem::path& out_dir) {
  std::error_code ec_glb, ec_json;
  const auto glb = std::filesystem::last_write_time(out_dir / "animation.glb", ec_glb);
  const auto json = std::filesystem::last_write_time(out_dir / "recording.json", ec_json);
  return !ec_glb && !ec_json && glb >= json;
}

}  // namespace

void add_render_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  struct Args {
    std::string out;
    std::vector<std::string> views;
    std::optional<int> width, height;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("render", "Render the frames of a finished run again (no re-solving)");
  cmd->add_option("OUT", a->out, "Output directory of `seatsim run`")->required();
  cmd->add_option("--view", a->views, "Views to draw: a recorded view name or a preset (left, right, front, rear, top, oblique)");
  cmd->add_option("--width", a->width, "Frame width in pixels");
  cmd->add_option("--height", a->height, "Frame height in pixels");
  cmd->add_option("--threads", a->threads, "Render threads (0: one per core)");
  cmd->callback([a, &global, &exit_code] {
    exit_code = guarded([&] {
      OutputOptions o;
      o.report = false;
      o.threads = a->threads;
      o.width = a->width;
      o.height = a->height;
      o.quiet = global.quiet;
      const OutputFolder folder = OutputFolder::reopen(a->out);
      o.animation = !animation_up_to_date(folder.path());
      // The GL contexts (and their shader compiling) need no recording: made on another core
      // while this one reads it.
      std::future<render::RenderContexts> contexts = render::start_render_contexts(render_options(o));
      const sim::Recording rec = sim::read_recording(folder.path(), {.channels = false});  // frames need no channels
      for (const std::string& name : a->views) {
        sim::ViewSpec v;
        bool found = false;
        for (const sim::ViewSpec& r : rec.scene.views)
          if (r.name == name) v = r, found = true;
        if (!found) v.name = name, v.preset = name;
        o.views.push_back(v);
      }
      render::RenderContexts ready = contexts.get();
      write_products(rec, folder, o, &ready);
      if (!o.animation && !o.quiet) std::cerr << "seatsim: kept animation.glb (newer than recording.json)\n";
      return kExitOk;
    });
  });
}

}  // namespace app
