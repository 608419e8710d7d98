#pragma once
// Helpers the fuzz targets share: a scratch folder for the files a reader opens by path, and the
// split of one fuzz input into several files.
//
// A bundle is one input that stands for several files. Its first part is the main file; every
// further part starts with a separator line that names the file it becomes:
//
//   title: two links            <- main file
//   seat: !include ../seats/seat.yaml
//   #=== file: ../seats/seat.yaml
//   nodes: ...                  <- the file ../seats/seat.yaml, relative to the main file's folder
//
// The fuzzer mutates every part, and the separator itself, like any other bytes.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace seatsim_fuzz {

// One part of a bundle: its name after the separator ("" for the main file) and its bytes.
struct BundlePart {
  std::string name;
  std::string_view content;
};

// Splits data at every line that starts with marker; the rest of that line is the part's name
// (trimmed). The first part (name "") is whatever comes before the first separator line.
std::vector<BundlePart> split_bundle(std::string_view data, std::string_view marker);

// A folder of this process's own under the system's temporary folder, emptied by every call so
// that nothing from one input leaks into the next. Removed at exit.
const std::filesystem::path& fresh_scratch();

// Writes content to scratch/relative, creating folders. Refuses (returns false) a name that is
// empty, absolute, or would leave the scratch folder, so a mutated name cannot write elsewhere.
bool write_scratch_file(const std::filesystem::path& scratch, const std::string& relative, std::string_view content);

}  // namespace seatsim_fuzz
