#include "render/video.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "common/interrupt.h"
#include "render/image.h"
#include "render/progress.h"

extern char** environ;

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {
const char* kFfmpegHint = "install FFmpeg: sudo apt-get install ffmpeg";
}

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& install_hint,
                          const std::function<void(const std::string&)>& on_line) {
  int pipefd[2];
  if (pipe(pipefd) != 0) throw RenderError("cannot create a pipe: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipefd[1], 1);
  posix_spawn_file_actions_adddup2(&actions, pipefd[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipefd[0]);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipefd[1]);
  if (rc != 0) {
    close(pipefd[0]);
    if (rc == ENOENT) throw RenderError(argv[0] + " not found on PATH: " + install_hint);
    throw RenderError("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  ProcessResult result;
  char buf[4096];
  size_t line_start = 0;
  // The output, polled so that SIGINT or SIGTERM to gimbal (handlers with SA_RESTART) ends the
  // child too, within 0.2 s: then Interrupted.
  bool stopped = false;
  while (true) {
    if (interrupt_requested() && !stopped) {
      kill(pid, SIGTERM);
      stopped = true;
    }
    pollfd pfd{pipefd[0], POLLIN, 0};
    const int ready = poll(&pfd, 1, 200);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = read(pipefd[0], buf, sizeof buf);
    if (n == 0 || (n < 0 && errno != EINTR)) break;
    if (n < 0) continue;
    result.output.append(buf, size_t(n));
    for (size_t nl; on_line && (nl = result.output.find('\n', line_start)) != std::string::npos; line_start = nl + 1)
      on_line(result.output.substr(line_start, nl - line_start));
  }
  close(pipefd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  throw_if_interrupted(argv[0]);
  return result;
}

VideoInfo probe_video(const fs::path& file) {
  const ProcessResult r = run_process(
      {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
       "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames:format=duration", "-of",
       "default=noprint_wrappers=1", file.string()},
      kFfmpegHint);
  if (r.exit_code != 0) throw RenderError(file.string() + ": ffprobe failed: " + r.output);
  VideoInfo info;
  std::istringstream in(r.output);
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "codec_name") info.codec = v;
    else if (k == "pix_fmt") info.pix_fmt = v;
    else if (k == "width") info.width = std::atoi(v.c_str());
    else if (k == "height") info.height = std::atoi(v.c_str());
    else if (k == "nb_read_frames") info.frames = std::atoi(v.c_str());
    else if (k == "duration") info.duration = std::atof(v.c_str());
    else if (k == "r_frame_rate") {
      const size_t slash = v.find('/');
      const double num = std::atof(v.c_str()), den = slash == std::string::npos ? 1 : std::atof(v.c_str() + slash + 1);
      info.fps = den > 0 ? num / den : 0;
    }
  }
  return info;
}

int count_frames(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw RenderError(folder.string() + ": no frames folder (run gimbal render first)");
  int n = 0, total = 0;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".png") ++total;
  char name[32];
  while (true) {
    std::snprintf(name, sizeof name, "%06d.png", n);
    if (!fs::exists(folder / name)) break;
    ++n;
  }
  if (n == 0) throw RenderError(folder.string() + ": no frames (000000.png missing)");
  if (n != total)
    throw RenderError(folder.string() + ": frames are not numbered contiguously (" + std::to_string(total) +
                      " PNGs, but " + name + " is missing)");
  uint32_t w = 0, h = 0;
  for (int k = 0; k < n; ++k) {
    std::snprintf(name, sizeof name, "%06d.png", k);
    check_png_complete(folder / name, &w, &h);
  }
  return n;
}

int video_frames(int n, const EncodeOptions& o) {
  if (o.frame_rate <= 0 || std::abs(o.frame_rate * o.speed - o.fps) <= 1e-9 * o.fps) return n;
  // ffmpeg's fps filter: output frame k shows the input frame nearest to its time k / fps.
  return int(std::lround(double(n) * o.fps / (o.frame_rate * o.speed)));
}

VideoInfo encode_video(const fs::path& folder, const fs::path& output, const EncodeOptions& o) {
  if (!(o.speed > 0) || !(o.fps > 0) || o.fps > 240)
    throw InputError("encode: --speed must be > 0 and --fps in (0, 240]");
  const int frames = count_frames(folder);
  const int expected = video_frames(frames, o);
  char rate[32], fps[32];
  std::snprintf(rate, sizeof rate, "%.17g", o.frame_rate > 0 ? o.frame_rate * o.speed : o.fps);
  std::snprintf(fps, sizeof fps, "%.17g", o.fps);
  // -xerror with -err_detect: a frame ffmpeg cannot decode fails the encode (without them it is
  // replaced by its neighbour and ffmpeg exits 0); count_frames has checked each PNG's CRCs.
  std::vector<std::string> argv = {"ffmpeg", "-y", "-hide_banner", "-loglevel", "error", "-nostats", "-progress",
                                   "pipe:1", "-xerror", "-err_detect", "crccheck+bitstream+buffer+explode",
                                   "-framerate", rate, "-start_number", "0", "-i", (folder / "%06d.png").string()};
  // Frames dropped or repeated to the video's rate (nothing to do when the rates agree).
  const std::string retime = expected == frames ? std::string() : std::string("fps=") + fps + ",";
  if (o.format == "mp4") {
    argv.insert(argv.end(), {"-vf", retime + "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p",
                             "-c:v", "libx264", "-preset", "medium", "-crf", "18", "-colorspace", "bt709",
                             "-color_primaries", "bt709", "-color_trc", "iec61966-2-1", "-color_range", "tv",
                             "-movflags", "+faststart"});
  } else if (o.format == "gif") {
    argv.insert(argv.end(), {"-vf", retime + "scale='min(640,iw)':-2:flags=lanczos,split[a][b];[a]palettegen=stats_mode=diff[p];"
                                    "[b][p]paletteuse=dither=bayer:bayer_scale=5:diff_mode=rectangle",
                             "-loop", "0"});
  } else if (o.format == "webm") {
    argv.insert(argv.end(), {"-vf", retime + "pad=ceil(iw/2)*2:ceil(ih/2)*2,format=yuv420p", "-c:v", "libvpx-vp9", "-b:v", "0",
                             "-crf", "32", "-deadline", "good", "-cpu-used", "5", "-row-mt", "1"});
  } else {
    throw InputError("unknown video format \"" + o.format + "\" (mp4, gif or webm)");
  }
  if (!retime.empty()) argv.insert(argv.end(), {"-r", fps});
  argv.insert(argv.end(), {"-frames:v", std::to_string(expected), output.string()});
  Progress progress(o.what, expected, o.quiet);
  std::string messages;   // ffmpeg's own lines, without the key=value progress lines
  // A video that is not complete is not left behind (interrupted, ffmpeg failed, disk full).
  std::error_code ec;
  ProcessResult r;
  try {
    r = run_process(argv, kFfmpegHint, [&](const std::string& line) {
      if (line.rfind("frame=", 0) == 0) progress.update(std::atoi(line.c_str() + 6));
      const size_t eq = line.find('=');
      if (eq == std::string::npos || line.find(' ') < eq) messages += line + "\n";
    });
  } catch (const Interrupted&) {
    fs::remove(output, ec);
    throw Interrupted(output.string() + ": encoding interrupted by " + interrupt_signal_name() +
                      "; the incomplete video was removed");
  }
  progress.finish();
  if (r.exit_code != 0) {
    fs::remove(output, ec);
    // ffmpeg's own words for a full disk blame the codec parameters first
    const bool full = r.output.find("No space left on device") != std::string::npos;
    throw RenderError(output.string() + ": ffmpeg failed (exit " + std::to_string(r.exit_code) + ")" +
                      (full ? ": the disk is full (No space left on device)" : "") + "; ffmpeg said: " + messages);
  }
  const VideoInfo info = probe_video(output);
  if (std::abs(info.frames - expected) > (expected == frames ? 0 : 1)) {
    fs::remove(output, ec);
    throw RenderError(output.string() + ": the video has " + std::to_string(info.frames) + " frames, " +
                      std::to_string(expected) + " expected from the " + std::to_string(frames) + " in " + folder.string());
  }
  return info;
}

}  // namespace gimbal::render
