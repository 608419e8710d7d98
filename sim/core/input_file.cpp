#include "sim/core/input_file.h"

#include "sim/core/file_name.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace sim {
namespace {

std::string describe_size(std::uintmax_t bytes) {
  std::ostringstream s;
  if (bytes >= (1u << 20)) s << static_cast<double>(bytes) / (1u << 20) << " MiB";
  else s << bytes << " bytes";
  return s.str();
}

// "a FIFO", "a character device", ... for a file that is not a regular file.
std::string describe_type(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void refuse(const InputFileRequest& r, const std::string& why) {
  throw InputError(r.where, r.key_path, "cannot read '" + r.written.string() + "': " + why);
}

void check_confinement(const InputFileRequest& r) {
  if (!r.confinement || !r.confinement->confined) return;
  if (r.written.is_absolute()) refuse(r, "absolute paths are not allowed in a confined deck (--confine)");
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::weakly_canonical(r.resolved, ec);
  if (ec || !r.confinement->allows(r.written, real))
    refuse(r, "it lies outside the folders a confined deck may read (" + r.resolved.string() +
                  " resolves to " + real.string() + ")");
}

void check_stat(const InputFileRequest& r, const struct stat& st) {
  if (!S_ISREG(st.st_mode)) refuse(r, "it is " + describe_type(st.st_mode) + ", expected a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > r.max_bytes)
    refuse(r, "it is " + describe_size(static_cast<std::uintmax_t>(st.st_size)) + ", more than the " +
                  describe_size(r.max_bytes) + " seatsim reads from one such file");
}

}  // namespace

Confinement Confinement::to(const std::vector<std::filesystem::path>& folders) {
  Confinement c;
  c.confined = true;
  for (const std::filesystem::path& f : folders) {
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::canonical(f, ec);
    if (ec || !std::filesystem::is_directory(real))
      throw InputError({}, "", "cannot confine to '" + f.string() + "': not an existing folder");
    c.folders.push_back(real);
  }
  return c;
}

bool Confinement::allows(const std::filesystem::path& written, const std::filesystem::path& resolved) const {
  if (!confined) return true;
  if (written.is_absolute()) return false;
  for (const std::filesystem::path& f : folders)
    if (lies_inside(resolved, f)) return true;
  return false;
}

void check_input_file(const InputFileRequest& r) {
  if (r.written.empty()) throw InputError(r.where, r.key_path, "expected a file name, found an empty one");
  check_confinement(r);
  struct stat st {};
  if (::stat(r.resolved.c_str(), &st) != 0) refuse(r, std::strerror(errno));
  check_stat(r, st);
}

std::string read_input_file(const InputFileRequest& r) {
  check_input_file(r);
  const int fd = ::open(r.resolved.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse(r, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::uintmax_t>(st.st_size) > r.max_bytes) {
    ::close(fd);
    check_stat(r, st);
    refuse(r, "it changed while being opened");
  }
  std::string content(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::read(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // shorter than it said (truncated meanwhile): keep what is there
    done += static_cast<size_t>(n);
  }
  ::close(fd);
  content.resize(done);
  return content;
}

}  // namespace sim
