#pragma once
// Videos through the FFmpeg command-line tools, always started with an argv vector (posix_spawnp),
// never through a shell: encode a folder of frames (000000.png ...) to mp4 (H.264, yuv420p,
// BT.709 tags), gif (one palette) or webm (VP9), then check the result with ffprobe.
#include <filesystem>
#include <string>
#include <vector>

namespace gimbal::render {

struct ProcessResult {
  int exit_code = -1;
  std::string output;   // stdout and stderr together
};

// Runs argv[0] (looked up on PATH) with the arguments and waits for it. RenderError when the
// program cannot be started; a missing program's message says `install_hint`.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& install_hint);

struct VideoInfo {
  std::string codec, pix_fmt;
  int width = 0, height = 0, frames = 0;
  double fps = 0, duration = 0;
};
VideoInfo probe_video(const std::filesystem::path& file);   // ffprobe -count_frames

// The number of frames in a folder: 000000.png ... contiguous (RenderError naming the first gap).
int count_frames(const std::filesystem::path& folder);

// Encodes `folder`'s frames to `output` (format mp4, gif or webm) at `fps`, then checks with
// ffprobe that the video has as many frames as the folder. Returns the probe.
VideoInfo encode_video(const std::filesystem::path& folder, const std::filesystem::path& output,
                       const std::string& format, int fps = 30);

}  // namespace gimbal::render
