// gimbal render | encode | strip | plot | diff, and the render half of `gimbal run` (docs/render.md).
#include "render/cli/render_commands.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <functional>
#include <memory>
#include <sstream>

#include "common/errors.h"
#include "common/interrupt.h"
#include "common/limits.h"
#include "render/diff.h"
#include "render/frames.h"
#include "render/plot.h"
#include "render/png_reader.h"
#include "render/run_reader.h"
#include "render/strip.h"
#include "render/view.h"
#include "render/video.h"

namespace gimbal {
namespace fs = std::filesystem;
using namespace gimbal::render;

namespace {

// Runs a command body, turning errors into the CLI's exit codes (2 bad input, 4 render failure).
int guarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "gimbal %s: %s\n", command, e.what());
    return interrupt_exit_code();
  } catch (const InputError& e) {
    std::fprintf(stderr, "gimbal %s: error: %s\n", command, e.what());
    return 2;
  } catch (const RenderError& e) {
    std::fprintf(stderr, "gimbal %s: error: %s\n", command, e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gimbal %s: error: %s\n", command, e.what());
    return 4;
  }
}

// WxH, each side in limits::kMinImageSide .. kMaxImageSide (checked before narrowing to int:
// 4294967456x120 is not 160x120).
void parse_size(const std::string& s, int& w, int& h) {
  if (s.empty()) return;
  const size_t x = s.find('x');
  char* end = nullptr;
  if (x != std::string::npos && x > 0 && std::isdigit(static_cast<unsigned char>(s[0])) &&
      x + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[x + 1]))) {
    const long lw = std::strtol(s.c_str(), &end, 10);
    const bool ok1 = end == s.c_str() + x;
    const long lh = std::strtol(s.c_str() + x + 1, &end, 10);
    const auto in_range = [](long v) { return v >= limits::kMinImageSide && v <= limits::kMaxImageSide; };
    if (ok1 && *end == '\0' && in_range(lw) && in_range(lh)) {
      w = int(lw);
      h = int(lh);
      return;
    }
  }
  throw InputError("--size: expected WxH, each " + std::to_string(limits::kMinImageSide) + ".." +
                   std::to_string(limits::kMaxImageSide) + ", e.g. 1280x720, not \"" + s + "\"");
}

// --chunk k/n (1 <= k <= n); empty: the whole render (1/1).
void parse_chunk(const std::string& s, int& k, int& n) {
  if (s.empty()) return;
  const size_t slash = s.find('/');
  char* end = nullptr;
  if (slash != std::string::npos) {
    k = int(std::strtol(s.c_str(), &end, 10));
    const bool ok1 = end == s.c_str() + slash && slash > 0;
    n = int(std::strtol(s.c_str() + slash + 1, &end, 10));
    if (ok1 && *end == '\0' && slash + 1 < s.size() && n >= 1 && k >= 1 && k <= n) return;
  }
  throw InputError("--chunk: expected k/n with 1 <= k <= n, e.g. 2/4, not \"" + s + "\"");
}

std::vector<double> parse_times(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') throw InputError("--times: \"" + item + "\" is not a number");
    if (!std::isfinite(v)) throw InputError("--times: \"" + item + "\" is not a finite time");
    out.push_back(v);
  }
  if (out.empty()) throw InputError("--times: expected t1,t2,...");
  if (out.size() > size_t(limits::kMaxStripSnapshots))
    throw InputError("--times: " + std::to_string(out.size()) + " times; a strip has at most " +
                     std::to_string(limits::kMaxStripSnapshots));
  return out;
}

// read_run, then on stderr what the reader had to leave out and how the simulation ended when it
// did not complete (a run that failed says so where it renders: render_frames).
RunData open_run(const fs::path& dir) {
  RunData run = read_run(dir);
  for (const auto& w : run.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (run.status == "interrupted")
    std::fprintf(stderr, "note: the simulation was interrupted at t = %g s; the run has %d frames\n", run.stopped_at,
                 run.frames());
  else if (run.status == "running")
    std::fprintf(stderr, "note: %s says the simulation is still running (or was killed): the run may be partial "
                 "(%d frames)\n", (run.dir / "summary.json").c_str(), run.frames());
  else if (run.status == "unknown")
    std::fprintf(stderr, "note: %s is missing or has no status: the run may be partial (%d frames)\n",
                 (run.dir / "summary.json").c_str(), run.frames());
  return run;
}

// The view folders of RUN/frames (one per rendered view).
std::vector<std::string> rendered_views(const fs::path& run_dir) {
  std::vector<std::string> out;
  const fs::path frames = run_dir / "frames";
  if (fs::is_directory(frames))
    for (const auto& e : fs::directory_iterator(frames))
      if (e.is_directory()) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path video_path(const RunData& run, const std::string& view, size_t views, const std::string& format) {
  return run.dir / ((views > 1 ? run.name + "-" + view : run.name) + "." + format);
}

// The frames' rate: from the times of the first two frames (gimbal:t), else the run's frame rate.
double frames_rate(const fs::path& folder, double fallback) {
  const fs::path f0 = folder / "000000.png", f1 = folder / "000001.png";
  if (!fs::exists(f0) || !fs::exists(f1)) return fallback;
  const auto t0 = read_png_with_time(f0).time, t1 = read_png_with_time(f1).time;
  return t0 && t1 && *t1 > *t0 ? 1.0 / (*t1 - *t0) : fallback;
}

int encode_views(const RunData& run, std::vector<std::string> views, EncodeOptions o, bool quiet) {
  if (!(o.speed > 0) || !(o.fps > 0) || o.fps > 240)
    throw InputError("encode: --speed must be > 0 and --fps in (0, 240]");
  if (views.empty()) views = rendered_views(run.dir);
  if (views.empty()) throw RenderError((run.dir / "frames").string() + ": no rendered frames (run gimbal render first)");
  for (const auto& v : views) {
    const fs::path out = video_path(run, v, views.size(), o.format);
    if (!quiet) std::fprintf(stderr, "encode %s -> %s\n", v.c_str(), out.c_str());
    o.frame_rate = frames_rate(run.dir / "frames" / v, run.frame_rate);
    o.quiet = quiet;
    o.what = "encode " + v;
    const VideoInfo info = encode_video(run.dir / "frames" / v, out, o);
    if (!quiet)
      std::fprintf(stderr, "  %s %dx%d %s, %d frames at %.3g fps, %.3f s (x%g of real time)\n", info.codec.c_str(),
                   info.width, info.height, info.pix_fmt.c_str(), info.frames, info.fps, info.duration, o.speed);
  }
  return 0;
}

// A number option given on the command line must be > 0 (CLI11 leaves it NaN otherwise).
std::optional<double> positive(double v, const char* option) {
  if (std::isnan(v)) return std::nullopt;
  if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string(option) + ": expected a number > 0, not " + std::to_string(v));
  return v;
}

// "RxC": rows and columns of a strip.
void parse_grid(const std::string& s, int& rows, int& columns) {
  if (s.empty()) return;
  char* end = nullptr;
  rows = int(std::strtol(s.c_str(), &end, 10));
  if (*end == 'x' || *end == 'X') columns = int(std::strtol(end + 1, &end, 10));
  if (*end != '\0' || rows < 1 || columns < 1 || rows * columns > 1000)
    throw InputError("--grid: expected RxC (rows x columns, at most 1000 tiles), e.g. 2x3, not \"" + s + "\"");
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

struct RenderArgs {
  std::string run, size;
  std::vector<std::string> views;
  std::string chunk;
  double magnify = kUnset, force_scale = kUnset, from = -1e300, to = 1e300;
  bool quiet = false, wireframe = false, joints = false, forces = false, no_overlay = false;
};

void add_render_command(CLI::App& app, int* exit_code) {
  auto ra = std::make_shared<RenderArgs>();
  auto* render = app.add_subcommand("render", "render every trajectory frame to RUN/frames/<view>/000000.png ...");
  render->add_option("run", ra->run, "run directory")->required();
  render->add_option("--view", ra->views,
                     "iso, side, front, top, side-ortho, front-ortho, top-ortho (preset:NAME always the preset) or a camera of "
                     "render.cameras; a+b = panels in one frame (repeatable)");
  render->add_option("--size", ra->size, "image size WxH (default render.size)");
  render->add_option("--magnify", ra->magnify, "flexible-body deformation factor > 0 (default render.magnify)");
  render->add_option("--force-scale", ra->force_scale, "reaction arrow length per newton, m/N (default render.force_scale, else auto)");
  render->add_option("--from", ra->from, "first time to render (s)");
  render->add_option("--to", ra->to, "last time to render (s)");
  render->add_option("--chunk", ra->chunk,
                     "k/n: render only the k-th of n equal slices of the frames, numbered as in the whole "
                     "(n processes render one run; encode once after all)");
  render->add_flag("--wireframe", ra->wireframe, "draw bodies as wireframes");
  render->add_flag("--joints", ra->joints, "draw joint markers");
  render->add_flag("--forces", ra->forces, "draw reaction-force arrows (outputs.csv <joint>.fx ...)");
  render->add_flag("--no-overlay", ra->no_overlay, "no time stamp or scene name");
  render->add_flag("-q,--quiet", ra->quiet, "no progress output");
  render->callback([ra, exit_code]() {
    *exit_code = guarded("render", [&] {
      RenderOptions o;
      o.views = ra->views;
      parse_size(ra->size, o.width, o.height);
      o.magnify = positive(ra->magnify, "--magnify");
      o.force_scale = positive(ra->force_scale, "--force-scale");
      o.from = ra->from;
      o.to = ra->to;
      parse_chunk(ra->chunk, o.chunk, o.chunks);
      if (ra->wireframe) o.wireframe = true;
      if (ra->joints) o.show_joints = true;
      if (ra->forces) o.show_forces = true;
      o.overlay = !ra->no_overlay;
      o.quiet = ra->quiet;
      const RunData run = open_run(ra->run);
      const RenderReport r = render_frames(run, o);
      if (!o.quiet)
        for (const auto& f : r.folders)
          std::fprintf(stderr, "wrote %d frames to %s (%.1f s, %.1f frames/s)\n", r.frames, f.c_str(), r.seconds,
                       r.frames * r.folders.size() / std::max(r.seconds, 1e-9));
      return 0;
    });
  });
}

void add_encode_command(CLI::App& app, int* exit_code) {
  struct EncodeArgs { std::string run; std::vector<std::string> views; EncodeOptions o; bool quiet = false; };
  auto ea = std::make_shared<EncodeArgs>();
  auto* encode = app.add_subcommand("encode", "encode each view's frames to a video with FFmpeg (real time by default)");
  encode->add_option("run", ea->run, "run directory")->required();
  encode->add_option("--format", ea->o.format, "mp4 (H.264), gif or webm (VP9)")->check(CLI::IsMember({"mp4", "gif", "webm"}));
  encode->add_option("--view", ea->views, "views to encode (default: every folder in RUN/frames)");
  encode->add_option("--speed", ea->o.speed, "simulated seconds per second of video: 1 real time (default), 0.25 slow motion x4");
  encode->add_option("--fps", ea->o.fps, "frames per second of the video (default 30)");
  encode->add_flag("-q,--quiet", ea->quiet, "no progress output");
  encode->callback([ea, exit_code]() {
    *exit_code = guarded("encode", [&] { return encode_views(open_run(ea->run), ea->views, ea->o, ea->quiet); });
  });
}

void add_strip_command(CLI::App& app, int* exit_code) {
  struct StripArgs {
    std::string run, times, view, size, output, grid, labels;
    std::optional<std::string> caption;
    int count = 0;
    double magnify = kUnset, force_scale = kUnset;
    bool ghost = false, quiet = false, no_labels = false;
  };
  auto sa = std::make_shared<StripArgs>();
  auto* strip = app.add_subcommand("strip", "one PNG of snapshots in rows and columns with labels (--ghost: overlaid)");
  strip->add_option("run", sa->run, "run directory")->required();
  auto* times = strip->add_option("--times", sa->times, "snapshot times t1,t2,... (s)");
  strip->add_option("--count", sa->count, "number of evenly spaced snapshots (default render.strip, 5)")->excludes(times);
  strip->add_option("--view", sa->view, "camera (default: render.strip.view, else the first of render.views)");
  strip->add_option("--grid", sa->grid, "RxC: rows and columns (default render.strip.grid, else one row up to 6)");
  strip->add_option("--caption", sa->caption, "a line of text under the tiles (default render.strip.caption)");
  auto* labels = strip->add_option("--labels", sa->labels, "per-tile labels l1,l2,... (default: the times)");
  strip->add_flag("--no-labels", sa->no_labels, "no labels under the tiles")->excludes(labels);
  strip->add_option("--size", sa->size, "tile size WxH (ghost: image size)");
  strip->add_option("--magnify", sa->magnify, "flexible-body deformation factor > 0");
  strip->add_option("--force-scale", sa->force_scale, "reaction arrow length per newton, m/N");
  strip->add_option("-o,--output", sa->output, "output PNG (default RUN/strip.png or RUN/ghost.png)");
  strip->add_flag("--ghost", sa->ghost, "overlay the poses in one image through one camera, older poses fainter");
  strip->add_flag("-q,--quiet", sa->quiet, "no output");
  strip->callback([sa, exit_code]() {
    *exit_code = guarded("strip", [&] {
      StripOptions o;
      if (!sa->times.empty()) o.times = parse_times(sa->times);
      if (sa->count != 0) {  // 0: render.strip's count
        if (sa->count < 1 || sa->count > limits::kMaxStripSnapshots)
          throw InputError("--count: expected 1.." + std::to_string(limits::kMaxStripSnapshots) + " snapshots");
        o.count = sa->count;
      }
      o.view = sa->view;
      parse_grid(sa->grid, o.rows, o.columns);
      o.caption = sa->caption;
      if (!sa->labels.empty()) o.labels = split_list(sa->labels);
      if (sa->no_labels) o.labels = std::vector<std::string>{};
      parse_size(sa->size, o.tile_width, o.tile_height);
      o.magnify = positive(sa->magnify, "--magnify");
      o.force_scale = positive(sa->force_scale, "--force-scale");
      o.ghost = sa->ghost;
      o.output = sa->output;
      const fs::path file = make_strip(open_run(sa->run), o);
      if (!sa->quiet) std::fprintf(stderr, "wrote %s\n", file.c_str());
      return 0;
    });
  });
}

void add_plot_command(CLI::App& app, int* exit_code) {
  struct PlotArgs { std::string run, y, x = "t", title, name, size; bool quiet = false; };
  auto pa = std::make_shared<PlotArgs>();
  auto* plot = app.add_subcommand("plot", "plot outputs.csv (or trajectory.csv) columns with gnuplot into RUN/plots/");
  plot->add_option("run", pa->run, "run directory")->required();
  plot->add_option("--y", pa->y, "column[,column...]")->required();
  plot->add_option("--x", pa->x, "x column (default t)");
  plot->add_option("--title", pa->title, "plot title (default: the scene name)");
  plot->add_option("--name", pa->name, "file name without .png (default: the columns)");
  plot->add_option("--size", pa->size, "image size WxH (default 1000x600)");
  plot->add_flag("-q,--quiet", pa->quiet, "no output");
  plot->callback([pa, exit_code]() {
    *exit_code = guarded("plot", [&] {
      PlotOptions o;
      std::stringstream in(pa->y);
      std::string c;
      while (std::getline(in, c, ',')) if (!c.empty()) o.y.push_back(c);
      o.x = pa->x;
      o.title = pa->title;
      o.name = pa->name;
      parse_size(pa->size, o.width, o.height);
      const fs::path file = make_plot(open_run(pa->run), o);
      if (!pa->quiet) std::fprintf(stderr, "wrote %s\n", file.c_str());
      return 0;
    });
  });
}

void add_diff_command(CLI::App& app, int* exit_code) {
  struct DiffArgs { std::string a, b, out; DiffOptions opt; bool quiet = false; };
  auto da = std::make_shared<DiffArgs>();
  auto* diff = app.add_subcommand("diff", "compare two images, frame folders or run directories (exit 1 when they differ)");
  diff->add_option("a", da->a, "image, folder or run directory (actual)")->required();
  diff->add_option("b", da->b, "image, folder or run directory (expected)")->required();
  diff->add_option("--tolerance", da->opt.pixel_tolerance, "per-channel difference a pixel may have (default 2)");
  diff->add_option("--max-fraction", da->opt.max_fraction, "fraction of pixels that may differ (default 0.001)");
  diff->add_option("--max-rms", da->opt.max_rms, "RMS limit over all pixels, 0-255 (default 0.5)");
  diff->add_option("-o,--output", da->out, "where diff images go (folder; a file for two images); none without it");
  diff->add_flag("-q,--quiet", da->quiet, "no per-image lines");
  diff->callback([da, exit_code]() {
    *exit_code = guarded("diff", [&] {
      fs::path a = da->a, b = da->b;
      // Two run directories: compare their renders.
      if (fs::is_directory(a / "frames") && fs::is_directory(b / "frames") && !fs::exists(a / "000000.png")) {
        a /= "frames";
        b /= "frames";
      }
      const DiffReport report = diff_paths(a, b, da->opt, da->out, da->quiet);
      const int failed = report.failed();
      if (!da->quiet)
        std::printf("%d of %zu images differ%s%s\n", failed, report.images.size(),
                    report.by_time ? " (frames paired by their time)" : "",
                    failed && da->out.empty() ? "; -o DIR writes diff images" : "");
      return failed ? 1 : 0;
    });
  });
}

}  // namespace

void add_render_commands(CLI::App& app, int* exit_code) {
  add_render_command(app, exit_code);
  add_encode_command(app, exit_code);
  add_strip_command(app, exit_code);
  add_plot_command(app, exit_code);
  add_diff_command(app, exit_code);
}

int render_defaults(const fs::path& run_dir, bool quiet) {
  return guarded("run", [&] {
    const RunData run = open_run(run_dir);
    RenderOptions o;
    o.quiet = quiet;
    // The views are panels of one video, unless their cameras see different deformation factors
    // (a panel shares its frame's scene): then one video per view.
    for (const std::string& v : run.render.views)
      if (view_magnify(run, v, std::nullopt) != view_magnify(run, run.render.views[0], std::nullopt)) o.views = run.render.views;
    const RenderReport r = render_frames(run, o);
    throw_if_interrupted("run");
    encode_views(run, r.views, EncodeOptions{}, quiet);
    throw_if_interrupted("run");
    StripOptions so;
    make_strip(run, so);
    // With several views, a strip of each other view too (its own deformation factor, its camera).
    const std::string strip_view = !run.render.strip.view.empty() ? run.render.strip.view : split_view(default_view(run))[0];
    for (const std::string& v : r.views) {
      if (v == strip_view || split_view(v).size() > 1) continue;
      StripOptions sv;
      sv.view = v;
      sv.output = run_dir / ("strip-" + v + ".png");
      make_strip(run, sv);
    }
    for (const PlotSetting& p : run.render.plots) {
      throw_if_interrupted("run");
      PlotOptions po;
      po.y = p.y;
      po.x = p.x;
      po.title = p.title;
      po.name = p.name;
      make_plot(run, po);
    }
    if (!quiet) std::fprintf(stderr, "rendered %s: frames, video, strips and %zu plots\n", run_dir.c_str(), run.render.plots.size());
    return 0;
  });
}

}  // namespace gimbal
