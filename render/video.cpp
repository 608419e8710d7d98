#include "render/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "sim/core/atomic_file.h"

extern char** environ;

namespace render {

std::optional<std::filesystem::path> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest(path);
  while (!rest.empty()) {
    const size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const std::filesystem::path candidate = std::filesystem::path(dir) / "ffmpeg";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

const char* video_extension(VideoCodec codec) { return codec == VideoCodec::Vp9Webm ? "webm" : "mp4"; }

std::string no_ffmpeg_note() {
  return "no video written: ffmpeg was not found on PATH (scripts/install-deps.sh installs it)";
}

namespace {

// The encoder's arguments. Both at one thread (libvpx's row threading off too): a multi-threaded
// encode may split the picture differently from run to run, and the bytes must not change.
// The presets are the fast ones (docs/performance.md, "Film"): a 300-frame high-speed film at
// 800 x 600 took 12.6 s of CPU for the WebM at libvpx's "good" deadline and 3.4 s for the MP4 at
// x264's "medium", against 2.2 s and 2.0 s here; the frames are flat line drawings, which the fast
// modes still code cleanly (the WebM about 30 % larger, the MP4 no larger).
std::vector<std::string> codec_args(VideoCodec codec) {
  if (codec == VideoCodec::Vp9Webm)
    // Constant quality (-b:v 0 -crf): line drawings on white stay sharp at a small size.
    return {"-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v", "0", "-crf", "32", "-deadline", "realtime",
            "-cpu-used", "8", "-row-mt", "0", "-threads", "1", "-f", "webm"};
  return {"-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", "-threads", "1", "-f", "mp4"};
}

}  // namespace

std::string encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_dir,
                         const std::filesystem::path& out, double fps, VideoCodec codec) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps > 0 ? fps : 25.0);
  const std::filesystem::path tmp = sim::temporary_path_for(out);
  const std::string input = (frames_dir / "frame_%04d.png").string();
  // Even sizes: yuv420p needs them. No metadata and bit-exact flags: no encoder version strings
  // or creation times in the file.
  std::vector<std::string> args = {ffmpeg.string(), "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                   "-i", input, "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2"};
  for (auto& a : codec_args(codec)) args.push_back(a);
  for (const char* a : {"-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact"}) args.push_back(a);
  args.push_back(tmp.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ); rc != 0)
    return "cannot start " + ffmpeg.string();
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return "ffmpeg failed on " + input;
  }
  sim::commit_file(tmp, out);
  return {};
}

}  // namespace render
