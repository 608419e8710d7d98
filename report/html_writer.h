#pragma once
// Document -> report.html (mustache template via mstch) and the assets it references.
#include <filesystem>
#include <string>
#include <vector>

#include "report/document.h"
#include "report/html_asset.h"
#include "report/interactive_page.h"

namespace report {

struct HtmlOutput {
  std::string html;
  std::vector<HtmlAsset> assets;    // SVG plots, report.css, copied frames, the interactive scripts
};

// Renders `doc` with `template_dir`/report.html; `assets_dir` is the folder name the page links
// to ("report_assets"). The page is the static report plus `interactive` (interactive_page.h):
// the static SVG figures stay, as the page without JavaScript and in print. Throws
// std::runtime_error when a template cannot be read.
HtmlOutput render_html(const Document& doc, const std::filesystem::path& template_dir, const std::string& assets_dir,
                       const InteractiveInputs& interactive);

}  // namespace report
