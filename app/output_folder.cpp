#include "app/output_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/file_name.h"

namespace app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "seatsim-output-folder-1";

[[noreturn]] void refuse(const fs::path& dir, const std::string& why) {
  throw sim::InputError({dir.string()}, "", "output folder: " + why);
}

// Every file below dir (symbolic links as themselves, never followed), relative, sorted.
std::vector<fs::path> list_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (!it->is_directory(ec) || it->is_symlink(ec)) files.push_back(it->path().lexically_relative(dir));
  std::sort(files.begin(), files.end());
  return files;
}

// What an earlier command recorded in OUT: manifest.json when it finished, .incomplete when it
// was killed (which lists only the kept files: all else is its own).
struct Record {
  bool finished = false;
  std::vector<fs::path> files, kept;
};

std::vector<fs::path> relative_paths(const fs::path& record, const nlohmann::json& list) {
  std::vector<fs::path> out;
  for (const auto& item : list) {
    const fs::path p = fs::path(item.get<std::string>()).lexically_normal();
    if (p.empty() || p.is_absolute() || *p.begin() == "..")
      refuse(record, "lists '" + p.string() + "', which is not a file inside the folder");
    out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<Record> read_record(const fs::path& dir) {
  for (const bool finished : {true, false}) {
    const fs::path file = dir / (finished ? OutputFolder::kManifest : OutputFolder::kMarker);
    std::ifstream in(file);
    if (!in) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.value("format", "") != kFormat) continue;
      return Record{finished, relative_paths(file, j.at("files")), relative_paths(file, j.at("kept"))};
    } catch (const nlohmann::json::exception&) {
      continue;  // not seatsim's: its name is taken by a file of others
    }
  }
  return std::nullopt;
}

std::string record_text(const std::vector<fs::path>& files, const std::vector<fs::path>& kept) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["files"] = nlohmann::json::array();
  for (const fs::path& f : files) j["files"].push_back(f.generic_string());
  j["kept"] = nlohmann::json::array();
  for (const fs::path& f : kept) j["kept"].push_back(f.generic_string());
  return j.dump(1) + "\n";
}

bool contains(const std::vector<fs::path>& sorted, const fs::path& p) {
  return std::binary_search(sorted.begin(), sorted.end(), p);
}

// Removes `rel` below dir unless it leads out of dir through a linked folder.
void remove_inside(const fs::path& dir, const fs::path& rel) {
  std::error_code ec;
  const fs::path parent = fs::weakly_canonical(dir / rel.parent_path(), ec);
  if (ec || !sim::lies_inside(parent, dir)) return;
  fs::remove(dir / rel, ec);
}

// Folders below dir left empty, deepest first.
void remove_empty_folders(const fs::path& dir) {
  std::vector<fs::path> folders;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec)) folders.push_back(it->path());
  std::sort(folders.rbegin(), folders.rend());
  for (const fs::path& f : folders)
    if (fs::is_empty(f, ec)) fs::remove(f, ec);
}

// Removes what an earlier command wrote, and temporaries of killed ones; returns the kept files.
std::vector<fs::path> clear_earlier_outputs(const fs::path& dir) {
  const std::optional<Record> earlier = read_record(dir);
  const std::vector<fs::path> kept = earlier ? earlier->kept : std::vector<fs::path>{};
  for (const fs::path& f : list_files(dir)) {
    const bool own = earlier && (earlier->finished ? contains(earlier->files, f) : !contains(kept, f));
    if (own || sim::is_temporary_name(f.filename().string())) remove_inside(dir, f);
  }
  if (earlier) {
    std::error_code ec;
    fs::remove(dir / OutputFolder::kManifest, ec);
    fs::remove(dir / OutputFolder::kMarker, ec);
  }
  remove_empty_folders(dir);
  return kept;
}

fs::path existing_or_new_folder(const std::string& out) {
  if (out.empty()) throw sim::InputError({"-o"}, "", "expected an output folder, found an empty name");
  const fs::path dir = out;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st)) refuse(dir, "it exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) refuse(dir, "cannot create it: " + ec.message());
  const fs::path real = fs::canonical(dir, ec);
  if (ec) refuse(dir, "cannot resolve it: " + ec.message());
  // A file made and removed at once: access() says yes to root in /proc and /sys.
  const fs::path probe = real / (".seatsim-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) refuse(dir, std::string("cannot write in it: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  return real;
}

}  // namespace

OutputFolder OutputFolder::claim(const std::string& out, bool force) {
  OutputFolder folder(existing_or_new_folder(out));
  folder.kept_ = clear_earlier_outputs(folder.dir_);
  std::vector<fs::path> others;
  for (const fs::path& f : list_files(folder.dir_))
    if (!contains(folder.kept_, f)) others.push_back(f);
  if (!others.empty() && !force)
    refuse(out, "it holds " + std::to_string(others.size()) + " file(s) that seatsim did not write (e.g. '" +
                    others.front().string() + "'); choose an empty or new folder, or pass --force to write beside them");
  folder.kept_.insert(folder.kept_.end(), others.begin(), others.end());
  std::sort(folder.kept_.begin(), folder.kept_.end());
  folder.mark();
  return folder;
}

OutputFolder OutputFolder::reopen(const std::string& out) {
  require_finished(out);
  OutputFolder folder(existing_or_new_folder(out));
  if (const std::optional<Record> r = read_record(folder.dir_)) folder.kept_ = r->kept;
  folder.mark();
  return folder;
}

void OutputFolder::require_finished(const std::string& out) {
  const fs::path dir = out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) refuse(dir, "no such folder");
  if (fs::exists(dir / kMarker, ec))
    refuse(dir, "the command that wrote it did not finish (it was killed or failed while writing; " +
                    (dir / kMarker).string() + " marks it): run it again");
  if (!fs::exists(dir / "recording.json", ec)) refuse(dir, "it holds no recording.json (is it the output of `seatsim run`?)");
}

void OutputFolder::mark() const {
  sim::set_output_root(dir_);
  try {
    sim::write_file_atomic(dir_ / kMarker, record_text({}, kept_));
  } catch (const std::exception& e) {
    refuse(dir_, std::string("cannot write in it: ") + e.what());
  }
}

std::vector<fs::path> OutputFolder::written_files() const {
  std::vector<fs::path> files;
  for (const fs::path& f : list_files(dir_))
    if (!contains(kept_, f) && f != kMarker && f != kManifest && !sim::is_temporary_name(f.filename().string()))
      files.push_back(f);
  return files;
}

void OutputFolder::finish() const {
  sim::write_file_atomic(dir_ / kManifest, record_text(written_files(), kept_));
  std::error_code ec;
  fs::remove(dir_ / kMarker, ec);
}

}  // namespace app
