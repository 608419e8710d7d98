#pragma once
// Reading a file that an input names (a deck, an include, an occupant file, test data, a mesh).
// Decks come from strangers (pull requests, other labs), so a named file is read only when it is
// a regular file of at most a stated size and, under confinement, lies inside the allowed folders.
// A FIFO, a device (/dev/zero, /dev/urandom), a socket or a folder is refused before it is read,
// so nothing blocks or fills memory. Every refusal is an InputError at the place that named it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/error.h"

namespace sim {

// The largest files seatsim reads, by kind (docs/robustness.md, "Limits").
inline constexpr std::uintmax_t kMaxDeckFileBytes = 16u << 20;   // a deck, an include, an occupant file
inline constexpr std::uintmax_t kMaxTestDataBytes = 512u << 20;  // one test-data file (CSV, ISO-MME)
inline constexpr std::uintmax_t kMaxMeshBytes = 256u << 20;      // one surface mesh (OBJ, STL, glTF)

// Where a deck may read from. Not confined: anywhere. Confined: only inside `folders` (canonical
// paths), never by an absolute path, and never through a symbolic link that leaves them.
struct Confinement {
  bool confined = false;
  std::vector<std::filesystem::path> folders;

  // Confinement to `folders` (each made canonical; a folder that does not exist is an error).
  static Confinement to(const std::vector<std::filesystem::path>& folders);
  // True when `written` (as the input wrote it) resolved to `resolved` may be read.
  bool allows(const std::filesystem::path& written, const std::filesystem::path& resolved) const;
};

// A request to read one named file.
struct InputFileRequest {
  std::filesystem::path written;   // as the input wrote it (for the absolute-path rule and messages)
  std::filesystem::path resolved;  // the path to open (relative to the reader's folder)
  std::uintmax_t max_bytes = kMaxDeckFileBytes;
  const Confinement* confinement = nullptr;  // nullptr: not confined
  SourceLocation where;            // where the file was named
  std::string key_path;            // the key that named it
};

// Throws InputError at request.where unless the file may be read: it exists, is a regular file
// (after following links), is at most max_bytes, and the confinement allows it.
void check_input_file(const InputFileRequest& request);

// check_input_file, then the whole content. Opens without blocking, so a FIFO swapped in after
// the check is still refused.
std::string read_input_file(const InputFileRequest& request);

}  // namespace sim
