#include "sim/core/atomic_file.h"

#include "sim/core/file_name.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {
namespace {

// Render threads write frames at the same time, so the root and the open temporaries are shared
// under one lock.
struct Outputs {
  std::mutex mutex;
  std::filesystem::path root;
  std::vector<std::filesystem::path> temporaries;
};

Outputs& outputs() {
  static Outputs o;
  return o;
}

void check_inside_root(const std::filesystem::path& root, const std::filesystem::path& target) {
  if (root.empty()) return;
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::weakly_canonical(std::filesystem::absolute(target), ec);
  if (ec || !lies_inside(real, root) || real == root)
    throw std::runtime_error("refusing to write " + target.string() + ": it lies outside the output folder " +
                             root.string());
}

void forget(const std::filesystem::path& temporary) {
  Outputs& o = outputs();
  const std::lock_guard lock(o.mutex);
  const auto it = std::find(o.temporaries.begin(), o.temporaries.end(), temporary);
  if (it != o.temporaries.end()) o.temporaries.erase(it);
}

void discard(const std::filesystem::path& temporary) {
  std::error_code ec;
  std::filesystem::remove(temporary, ec);
  forget(temporary);
}

}  // namespace

void set_output_root(const std::filesystem::path& root) {
  Outputs& o = outputs();
  const std::lock_guard lock(o.mutex);
  o.root = root.empty() ? root : std::filesystem::weakly_canonical(std::filesystem::absolute(root));
}

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  Outputs& o = outputs();
  const std::lock_guard lock(o.mutex);
  check_inside_root(o.root, target);
  std::filesystem::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  o.temporaries.push_back(tmp);
  return tmp;
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  forget(temporary);
  if (ec) {
    discard(temporary);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
  }
}

void write_file_atomic(const std::filesystem::path& target, std::string_view content) {
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::filesystem::path tmp = temporary_path_for(target);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw std::runtime_error("write failed: " + tmp.string());
  } catch (...) {
    discard(tmp);
    throw;
  }
  commit_file(tmp, target);
}

void remove_temporaries() {
  Outputs& o = outputs();
  const std::lock_guard lock(o.mutex);
  for (const std::filesystem::path& t : o.temporaries) {
    std::error_code ec;
    std::filesystem::remove(t, ec);
  }
  o.temporaries.clear();
}

bool is_temporary_name(const std::string& file_name) {
  static const std::regex pattern(R"(.+\.tmp-[0-9]+)");
  return std::regex_match(file_name, pattern);
}

}  // namespace sim
