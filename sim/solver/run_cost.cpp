#include "sim/solver/run_cost.h"

#include <cmath>

#include "sim/solver/recorder.h"

namespace sim::solver {
namespace {

// Bytes of one sample of one channel in channels/*.csv: about 12 significant characters and a
// separator (sim/io/recording_io.cpp writes shortest round-trip numbers).
constexpr double kBytesPerValue = 13.0;
// A frame PNG at zlib level 1 holds about 0.15 bytes a pixel (CAMI A83-085 at 800 x 600: 60 to
// 80 kB a frame).
constexpr double kBytesPerPixel = 0.15;

}  // namespace

RunCost estimate_run_cost(const Model& m) {
  RunCost c;
  const bool fixed = m.solver.integrator == "rk4" || m.solver.integrator == "adams";
  c.steps = m.solver.t_end / (fixed ? m.solver.dt : std::min(m.solver.dt_max, m.output.channel_interval));
  c.steps_lower_bound = !fixed;
  Recording declared;
  const Recorder recorder(m, declared);
  c.channels = static_cast<long>(declared.channels.size());
  c.samples = std::lround(std::floor(m.solver.t_end / m.output.channel_interval + 1e-9)) + 1;
  c.snapshots = std::lround(std::floor(m.solver.t_end / m.output.print_interval + 1e-9)) + 1;
  // Film snapshots (output.film_interval) are frames of every view besides the print ones.
  const long films = m.output.film_interval > 0.0 ? std::lround(std::floor(m.solver.t_end / m.output.film_interval + 1e-9)) + 1 : 0;
  c.snapshots += films;
  c.channel_bytes = kBytesPerValue * static_cast<double>(c.samples) * static_cast<double>(c.channels + 1);
  if (m.output.frames) {
    const std::vector<ViewSpec> views = m.output.views.empty() ? std::vector<ViewSpec>{ViewSpec{}} : m.output.views;
    for (const ViewSpec& v : views) {
      c.frames += c.snapshots;
      c.frame_bytes += kBytesPerPixel * v.width * v.height_px * static_cast<double>(c.snapshots);
    }
  }
  return c;
}

}  // namespace sim::solver
