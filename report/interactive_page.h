#pragma once
// What makes report.html interactive (docs/report.md, "Interactive report"): the time-history
// plots' data as JSON for the page, the scripts that draw them with a shared time cursor, and
// the 3-D viewer's files (three.js from the build's npm packages, animation.glb as base64).
// Without JavaScript the page is the static report: the scripts only replace and add.
#include <filesystem>
#include <string>
#include <vector>

#include "report/document.h"
#include "report/html_asset.h"

namespace report {

struct InteractiveInputs {
  std::vector<double> snapshot_times;    // s, Recording::snapshots[i].time (= frame i, glb key i)
  double time_scale = 1.0;               // s of animation.glb per s of crash (SceneInfo)
  std::filesystem::path animation_glb;   // empty or absent: no 3-D viewer
  std::filesystem::path js_modules;      // npm packages holding three/ (SEATSIM_JS_MODULES_DIR)
};

struct InteractivePage {
  std::string data_json;                 // for <script type="application/json">: no <, > or &
  std::vector<std::string> scripts;      // asset names, in load order
  std::vector<HtmlAsset> assets;         // the scripts, three.js, animation_glb.js
};

// The interactive part of `doc`'s page; `template_dir`/interactive/ holds the report's own
// scripts. Throws std::runtime_error when one of them or animation.glb cannot be read.
InteractivePage interactive_page(const Document& doc, const InteractiveInputs& in, const std::filesystem::path& template_dir);

}  // namespace report
