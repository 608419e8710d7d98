#pragma once
// One file of report_assets/: written from memory or copied from a file.
#include <filesystem>
#include <string>

namespace report {

struct HtmlAsset {
  std::string name;                 // file name under the assets folder
  std::string content;              // written as is, when source is empty
  std::filesystem::path source;     // a file to copy (a frame PNG, three.js)
};

}  // namespace report
