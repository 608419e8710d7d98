#include "report/interactive_page.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "report/base64.h"
#include "report/plot_json.h"

namespace report {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The report's own scripts, in load order: the cursor first (the others listen to it).
constexpr const char* kOwnScripts[] = {"cursor.js", "timebar.js", "plots.js", "viewer.js"};

// three.js r147, the last release with classic (non-module) builds: a page opened from a file
// may not load ES modules (Chromium refuses file:// module scripts as cross-origin).
struct Vendored {
  const char* source;  // below node_modules/three/
  const char* name;    // in report_assets/
};
constexpr Vendored kThree[] = {{"build/three.min.js", "three.min.js"},
                               {"examples/js/loaders/GLTFLoader.js", "three-GLTFLoader.js"},
                               {"examples/js/controls/OrbitControls.js", "three-OrbitControls.js"},
                               {"LICENSE", "three-LICENSE.txt"}};

// The viewer's files, when the build installed three.js and the run wrote animation.glb. Without
// them the viewer says which is missing and the plots still work.
void add_viewer(const InteractiveInputs& in, InteractivePage& page) {
  const fs::path three = in.js_modules / "three";
  std::error_code ec;
  if (fs::is_regular_file(three / kThree[0].source, ec))
    for (const Vendored& v : kThree) {
      page.assets.push_back({v.name, "", three / v.source});
      if (fs::path(v.name).extension() == ".js") page.scripts.push_back(v.name);
    }
  if (!in.animation_glb.empty() && fs::is_regular_file(in.animation_glb, ec)) {
    page.assets.push_back({"animation_glb.js", "window.SEATSIM_ANIMATION_GLB = \"" + base64(read_bytes(in.animation_glb)) + "\";\n", {}});
    page.scripts.push_back("animation_glb.js");
  }
}

// JSON that can stand inside <script> and is still well-formed XML: '<', '>' and '&' (which occur
// only inside strings) as \u escapes, so that "</script>" in a label cannot end the element.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

// The page's data: every time-history plot, the snapshot times and the cursor's range.
std::string data_json(const Document& doc, const InteractiveInputs& in, bool animation) {
  nlohmann::json plots = nlohmann::json::array();
  double lo = in.snapshot_times.empty() ? 0.0 : in.snapshot_times.front();
  double hi = in.snapshot_times.empty() ? 0.0 : in.snapshot_times.back();
  for (const Section& s : doc.sections)
    for (const Block& b : s.blocks)
      if (const auto* f = std::get_if<Figure>(&b))
        if (auto p = plot_json(*f)) {
          // A comparison report has no snapshots: the cursor then spans its plots.
          if (in.snapshot_times.empty())
            for (const auto& series : (*p)["series"])
              for (const auto& x : series["x"])
                if (x.is_number()) {
                  lo = std::min(lo, x.get<double>() * (*p)["x_to_s"].get<double>());
                  hi = std::max(hi, x.get<double>() * (*p)["x_to_s"].get<double>());
                }
          plots.push_back(std::move(*p));
        }
  const nlohmann::json data{{"plots", plots},       {"snapshot_times", in.snapshot_times}, {"t_start", lo},
                            {"t_end", hi},          {"time_scale", in.time_scale},         {"animation", animation}};
  return script_safe(data.dump());
}

}  // namespace

InteractivePage interactive_page(const Document& doc, const InteractiveInputs& in, const fs::path& template_dir) {
  InteractivePage page;
  add_viewer(in, page);
  const bool animation = std::any_of(page.assets.begin(), page.assets.end(), [](const HtmlAsset& a) { return a.name == "animation_glb.js"; });
  for (const char* name : kOwnScripts) {
    page.assets.push_back({name, read_bytes(template_dir / "interactive" / name), {}});
    page.scripts.push_back(name);
  }
  page.data_json = data_json(doc, in, animation);
  return page;
}

}  // namespace report
