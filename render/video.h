#pragma once
// A view's film with ffmpeg: an MP4 (H.264) and a WebM (VP9) of its frame PNGs. Run by
// posix_spawn (fork+exec), never by a plain fork: TOOLCHAIN.md says a forked child of an OSMesa
// process hangs. The frames carry the time stamp and scale bar (render/frame.cpp), so the films
// inherit them: nothing is drawn here.
#include <filesystem>
#include <optional>
#include <string>

namespace render {

// The ffmpeg executable found on PATH, or nullopt.
std::optional<std::filesystem::path> find_ffmpeg();

enum class VideoCodec { H264Mp4, Vp9Webm };

// "mp4" or "webm": the file extension of a codec's container.
const char* video_extension(VideoCodec codec);

// What `run` and the report say when frames were drawn and no ffmpeg was found.
std::string no_ffmpeg_note();

// frames_dir/frame_%04d.png -> out (yuv420p, `fps` frames a second), written to a temporary name
// and renamed. One encoder thread and bit-exact muxing with no metadata: the same frames give
// the same bytes. Returns an empty string on success, else what went wrong.
std::string encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_dir,
                         const std::filesystem::path& out, double fps, VideoCodec codec = VideoCodec::H264Mp4);

}  // namespace render
