#pragma once
// Videos through the FFmpeg command-line tools, always started with an argv vector (posix_spawnp),
// never through a shell: encode a folder of frames (000000.png ...) to mp4 (H.264, yuv420p,
// BT.709 tags), gif (one palette) or webm (VP9), then check the result with ffprobe.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gimbal::render {

struct ProcessResult {
  int exit_code = -1;
  std::string output;   // stdout and stderr together
};

// Runs argv[0] (looked up on PATH) with the arguments and waits for it. RenderError when the
// program cannot be started; a missing program's message says `install_hint`. `on_line`, when
// given, sees each line of output as it comes.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& install_hint,
                          const std::function<void(const std::string&)>& on_line = {});

struct VideoInfo {
  std::string codec, pix_fmt;
  int width = 0, height = 0, frames = 0;
  double fps = 0, duration = 0;
};
VideoInfo probe_video(const std::filesystem::path& file);   // ffprobe -count_frames

// The number of frames in a folder: 000000.png ... contiguous (RenderError naming the first gap).
int count_frames(const std::filesystem::path& folder);

struct EncodeOptions {
  std::string format = "mp4";      // mp4, gif or webm
  double fps = 30;                 // of the video
  double speed = 1;                // simulated seconds per second of video (1 real time, 0.25 slow motion)
  double frame_rate = 30;          // of the frames (the trajectory's rate); <= 0: one video frame per PNG
  bool quiet = true;               // no progress line
  std::string what = "encode";     // the progress line's name
};

// The number of video frames for n PNGs at frame_rate shown at `speed` in a video of `fps`: the
// frames are dropped or repeated to keep the time (n itself when frame_rate * speed == fps).
int video_frames(int n, const EncodeOptions& options);

// Encodes `folder`'s frames to `output`, then checks with ffprobe that the video has the frames it
// should (video_frames). Returns the probe. InputError for a speed or fps <= 0.
VideoInfo encode_video(const std::filesystem::path& folder, const std::filesystem::path& output,
                       const EncodeOptions& options);

}  // namespace gimbal::render
