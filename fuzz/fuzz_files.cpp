// The scratch folder and bundle split of fuzz_files.h.
#include "fuzz/fuzz_files.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace seatsim_fuzz {
namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

struct Scratch {
  fs::path root;
  Scratch() {
    std::error_code ec;
    fs::path base = fs::temp_directory_path(ec);
    if (ec) base = "/tmp";
    root = base / ("seatsim-fuzz-" + std::to_string(::getpid()));
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

}  // namespace

std::vector<BundlePart> split_bundle(std::string_view data, std::string_view marker) {
  std::vector<BundlePart> parts;
  parts.push_back({"", {}});
  size_t part_start = 0;
  size_t line_start = 0;
  while (line_start <= data.size()) {
    size_t line_end = data.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = data.size();
    const std::string_view line = data.substr(line_start, line_end - line_start);
    if (line.substr(0, marker.size()) == marker) {
      parts.back().content = data.substr(part_start, line_start - part_start);
      parts.push_back({std::string(trim(line.substr(marker.size()))), {}});
      part_start = std::min(line_end + 1, data.size());
    }
    if (line_end == data.size()) break;
    line_start = line_end + 1;
  }
  parts.back().content = data.substr(part_start);
  return parts;
}

const fs::path& fresh_scratch() {
  static const Scratch scratch;
  std::error_code ec;
  fs::remove_all(scratch.root, ec);
  fs::create_directories(scratch.root, ec);
  if (ec) {
    std::fprintf(stderr, "seatsim_fuzz: cannot create %s: %s\n", scratch.root.c_str(), ec.message().c_str());
    std::abort();
  }
  return scratch.root;
}

bool write_scratch_file(const fs::path& scratch, const std::string& relative, std::string_view content) {
  if (relative.empty() || relative.find('\0') != std::string::npos) return false;
  const fs::path rel = fs::path(relative).lexically_normal();
  if (rel.is_absolute() || rel.empty() || *rel.begin() == ".." || rel.filename().empty()) return false;
  const fs::path target = scratch / rel;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) return false;
  std::ofstream out(target, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return static_cast<bool>(out);
}

}  // namespace seatsim_fuzz
