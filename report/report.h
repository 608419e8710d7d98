#pragma once
// The test-comparison report: what ran, what happened, how it compares with the test and
// whether it passes. Reads only a sim::Recording and the frame PNGs the renderer wrote.
//
//   write_report(rec, OUT, opt)  -> OUT/report.html, OUT/report_assets/, OUT/report.pdf,
//                                   OUT/summary.json, OUT/junit.xml  (each written atomically)
//   write_comparison(a, b, ...)  -> OUT/report.html, OUT/report_assets/, OUT/report.pdf
//                                   (`seatsim compare OUT_A OUT_B`: run A against run B)
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/recording.h"

namespace report {

// The frames one camera view left in OUT/frames/<view>/. frames[i] is frame_NNNN.png with
// NNNN = i, i.e. the picture of Recording::snapshots[i].
struct ViewFrames {
  std::string view;                            // folder name = ViewSpec::name
  std::filesystem::path strip;                 // strip.png; empty when absent
  std::vector<std::filesystem::path> frames;   // frame_0000.png ... in index order
};

// A standard's minimum crash pulse, drawn behind the sled acceleration: a triangle from
// (t_start, 0) up to (t_start + rise_time, peak) and down to (t_start + duration, 0)
// (14 CFR 25.562(b): the test pulse must reach the peak within the rise time and give at least the
// velocity change). The pulse plot then shows the sled acceleration and velocity along
// `direction_S`, the standard's impact-velocity direction in sled axes, so that a Test 1 pulse
// (60° to the longitudinal axis) is compared along its own direction, not by its x component.
struct MinimumPulse {
  std::string label = "minimum pulse";  // e.g. "14 CFR 25.562(b)(2) Test 2 minimum: 16 g within 90 ms"
  double t_start = 0.0;                 // s
  double rise_time = 0.090;             // s
  double duration = 0.180;              // s (total, start to end)
  // m/s², the acceleration along direction_S at the apex; a deceleration is negative, as in
  // sled.accel.x of a forward sled test.
  double peak = -16.0 * 9.80665;
  double velocity_change = 0.0;         // m/s, printed in the legend when > 0
  // Unit vector in sled axes S (x forward, y left, z up); (1, 0, 0): the plot shows sled.accel.x.
  std::array<double, 3> direction_S{1.0, 0.0, 0.0};
};

struct ReportOptions {
  std::vector<ViewFrames> frames;       // empty: the report says that frames were skipped
  std::string frames_skipped_reason = "frames were not rendered (no OSMesa or --no-frames)";
  std::string video_note;               // not empty: frames were drawn but no video written, and why
  std::optional<MinimumPulse> minimum_pulse;
  std::string title;                    // overrides SceneInfo::title when not empty
  // Which deck unit system to display in; unset: Recording::scene.deck_units.
  std::optional<sim::UnitSystem> display_units;
  int max_strip_frames = 9;             // frames per view in the contact sheet when no strip_times
  // Folder of report.html, report.css (mustache templates); empty: SEATSIM_TEMPLATE_DIR.
  std::filesystem::path template_dir;
};

// The frames among `files` (paths relative to out_dir, e.g. a run's manifest): frames/<view>/
// strip.png and frames/<view>/frame_NNNN.png, views in name order, frames in number order.
std::vector<ViewFrames> frames_from_files(const std::filesystem::path& out_dir,
                                          const std::vector<std::filesystem::path>& files);

// frames_from_files of every file below `frames_dir` (= OUT/frames). A missing folder gives an
// empty list. For tools and tests; a command takes the frames from its manifest.
std::vector<ViewFrames> find_frames(const std::filesystem::path& frames_dir);

// Writes the full report of one run into out_dir. Throws std::runtime_error naming the file
// that could not be written.
void write_report(const sim::Recording& rec, const std::filesystem::path& out_dir, const ReportOptions& options);

// Writes an already built document as OUT/<stem>.html, OUT/<stem>_assets/ and OUT/<stem>.pdf,
// with the run report's templates (empty template_dir: SEATSIM_TEMPLATE_DIR) and so its look;
// `interactive` as render_html takes it (default: the plots interactive, no 3-D viewer, and no
// npm packages: no three.js copied).
struct Document;
struct InteractiveInputs;
void write_document_files(const Document& doc, const std::filesystem::path& out_dir, const std::string& stem,
                          const std::filesystem::path& template_dir, const InteractiveInputs& interactive);
void write_document_files(const Document& doc, const std::filesystem::path& out_dir, const std::string& stem,
                          const std::filesystem::path& template_dir = {});

// Writes only summary.json and junit.xml (a run stopped before its report).
void write_summary(const sim::Recording& rec, const std::filesystem::path& out_dir);

// Writes a report overlaying run `a` on run `b` (labels[0] for a, labels[1] for b) into out_dir.
void write_comparison(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                      const std::filesystem::path& out_dir, const ReportOptions& options);

}  // namespace report
