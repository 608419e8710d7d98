#pragma once
// The folder a command writes (OUT), owned by the run that writes it:
//   - checked before any work: a path was given, it is a folder or can be made one, and a file can
//     be made in it (so /proc, /dev/null or a read-only folder fail at once, not after the solve);
//   - what an earlier run wrote there is removed first: its manifest.json lists it, and a run that
//     was killed left its .incomplete marker, which lists what it found there. So no file of
//     another run ends up in a report;
//   - files that seatsim did not write make the run refuse, unless --force: then they are kept,
//     listed, and never read;
//   - temporaries (*.tmp-PID) that a killed run left are swept;
//   - while a command works, OUT/.incomplete marks the folder; `report` and `render` refuse one;
//   - at the end manifest.json lists every file seatsim wrote there, and the marker goes.
// Every write is confined to OUT (sim::set_output_root).
#include <filesystem>
#include <string>
#include <vector>

namespace app {

class OutputFolder {
 public:
  // For `run` and `compare`: a fresh output folder. Throws sim::InputError (exit 2) naming the
  // path when it cannot be one, or when it holds files of others and `force` is false.
  static OutputFolder claim(const std::string& out, bool force);
  // For `render` and `report`: the folder of a finished run, to add to. Throws sim::InputError
  // when it is not one, or when the run that wrote it did not finish (.incomplete).
  static OutputFolder reopen(const std::string& out);
  // What reopen checks, without marking the folder: for work that can still refuse its input
  // (report --test) before the folder is touched.
  static void require_finished(const std::string& out);

  const std::filesystem::path& path() const { return dir_; }
  // Files below OUT that seatsim wrote (relative, sorted): all but the kept ones and the marker.
  std::vector<std::filesystem::path> written_files() const;
  // Writes manifest.json and removes the marker: the folder is complete.
  void finish() const;

  static constexpr const char* kMarker = ".incomplete";
  static constexpr const char* kManifest = "manifest.json";

 private:
  explicit OutputFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void mark() const;

  std::filesystem::path dir_;
  std::vector<std::filesystem::path> kept_;  // files of others, relative, sorted
};

}  // namespace app
