// The public entry points: build the Document once, write it as HTML and PDF, and write the
// machine-readable verdicts. Every file goes through a temporary name (sim/core/atomic_file.h).
#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "report/build_report.h"
#include "report/html_writer.h"
#include "report/pdf_writer.h"
#include "report/report.h"
#include "report/summary_json.h"
#include "sim/core/atomic_file.h"

namespace report {
namespace {

namespace fs = std::filesystem;

void copy_file_atomic(const fs::path& source, const fs::path& target) {
  std::ifstream in(source, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + source.string());
  std::ostringstream s;
  s << in.rdbuf();
  sim::write_file_atomic(target, s.str());
}

// report_assets/ belongs to the report: files an earlier report left there (a plot for a
// channel that is gone) are removed so the folder holds exactly what report.html uses.
void remove_stale_assets(const fs::path& dir, const std::vector<HtmlAsset>& assets) {
  std::set<std::string> keep;
  for (const HtmlAsset& a : assets) keep.insert(a.name);
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && !keep.count(e.path().filename().string())) stale.push_back(e.path());
  for (const fs::path& p : stale) fs::remove(p);
}

// The interactive page's inputs: the run's snapshot times, and its animation.glb when the run
// wrote one beside the report (seatsim run, or a finished run's folder for seatsim report).
InteractiveInputs interactive_inputs(const sim::Recording* rec, const fs::path& out_dir) {
  InteractiveInputs in;
  in.js_modules = SEATSIM_JS_MODULES_DIR;
  if (!rec) return in;
  for (const sim::Snapshot& s : rec->snapshots) in.snapshot_times.push_back(s.time);
  in.time_scale = rec->scene.animation_time_scale;
  in.animation_glb = out_dir / "animation.glb";
  return in;
}

}  // namespace

std::vector<ViewFrames> frames_from_files(const fs::path& out_dir, const std::vector<fs::path>& files) {
  static const std::regex frame_name(R"(frame_(\d+)\.png)");
  std::map<std::string, ViewFrames> views;  // by view name, so in name order
  std::map<std::string, std::vector<std::pair<long, fs::path>>> frames;
  for (const fs::path& f : files) {
    // frames/<view>/<file>
    std::vector<std::string> parts;
    for (const fs::path& part : f) parts.push_back(part.string());
    if (parts.size() != 3 || parts[0] != "frames") continue;
    const std::string& view = parts[1];
    std::smatch m;
    if (parts[2] == "strip.png") views[view].strip = out_dir / f;
    else if (std::regex_match(parts[2], m, frame_name)) frames[view].emplace_back(std::stol(m[1].str()), out_dir / f);
    else continue;
    views[view].view = view;
  }
  std::vector<ViewFrames> out;
  for (auto& [name, v] : views) {
    std::vector<std::pair<long, fs::path>>& list = frames[name];
    std::sort(list.begin(), list.end());
    for (auto& [i, p] : list) v.frames.push_back(p);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<ViewFrames> find_frames(const fs::path& frames_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(frames_dir, ec)) return {};
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(frames_dir))
    if (e.is_regular_file()) files.push_back("frames" / fs::relative(e.path(), frames_dir));
  return frames_from_files(frames_dir.parent_path(), files);
}

void write_document_files(const Document& doc, const fs::path& out_dir, const std::string& stem, const fs::path& templates,
                          const InteractiveInputs& interactive) {
  const std::string assets_dir = stem + "_assets";
  fs::create_directories(out_dir / assets_dir);
  const HtmlOutput html =
      render_html(doc, templates.empty() ? fs::path(SEATSIM_TEMPLATE_DIR) : templates, assets_dir, interactive);
  for (const HtmlAsset& a : html.assets) {
    const fs::path target = out_dir / assets_dir / a.name;
    if (a.source.empty()) sim::write_file_atomic(target, a.content);
    else copy_file_atomic(a.source, target);
  }
  sim::write_file_atomic(out_dir / (stem + ".html"), html.html);
  remove_stale_assets(out_dir / assets_dir, html.assets);
  const fs::path pdf = out_dir / (stem + ".pdf");
  const fs::path tmp = sim::temporary_path_for(pdf);
  try {
    write_pdf(doc, tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  sim::commit_file(tmp, pdf);
}

void write_document_files(const Document& doc, const fs::path& out_dir, const std::string& stem, const fs::path& templates) {
  write_document_files(doc, out_dir, stem, templates, InteractiveInputs{});
}

void write_report(const sim::Recording& rec, const fs::path& out_dir, const ReportOptions& options) {
  const Document doc = build_document(rec, options);
  write_document_files(doc, out_dir, "report", options.template_dir, interactive_inputs(&rec, out_dir));
  write_summary(rec, out_dir);
}

void write_summary(const sim::Recording& rec, const fs::path& out_dir) {
  sim::write_file_atomic(out_dir / "summary.json", summary_json(rec));
  sim::write_file_atomic(out_dir / "junit.xml", junit_xml(rec));
}

void write_comparison(const sim::Recording& a, const sim::Recording& b, const std::array<std::string, 2>& labels,
                      const fs::path& out_dir, const ReportOptions& options) {
  const Document doc = build_comparison_document(a, b, labels, options);
  // Two runs: no one animation to show, but the plots and the cursor.
  write_document_files(doc, out_dir, "report", options.template_dir, interactive_inputs(nullptr, out_dir));
}

}  // namespace report
