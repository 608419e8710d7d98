#pragma once
// Files appear whole or not at all: write to a temporary name beside the target, then rename.
// A run that fails removes its temporaries (remove_temporaries); one killed outright leaves at
// most "*.tmp-<pid>" files, which the next run into the same folder sweeps.
//
// Every file is written below one output root when one is set (set_output_root): a target that
// resolves outside it (through "..", an absolute name or a symbolic link) is refused before it is
// opened, so no name from a deck can make seatsim write elsewhere.
#include <filesystem>
#include <string_view>

namespace sim {

// From now on every target must lie inside `root` (made canonical). Empty: no restriction.
void set_output_root(const std::filesystem::path& root);

// The temporary name for `target` (same folder, so the rename is atomic). Checks that target lies
// inside the output root (std::runtime_error otherwise) and remembers the temporary until it is
// committed or removed.
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Renames `temporary` onto `target`, creating target's folder first. Throws std::runtime_error.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target);

// Writes `content` to `target` through a temporary file. Throws std::runtime_error naming the
// file; the temporary is removed then.
void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Removes every temporary made and not yet committed (after an error, before exiting).
void remove_temporaries();

// True for a name that temporary_path_for makes ("report.pdf.tmp-1234").
bool is_temporary_name(const std::string& file_name);

}  // namespace sim
