#include "render/frames.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/interrupt.h"
#include "render/gl_renderer.h"
#include "render/png_writer.h"
#include "render/view.h"

namespace gimbal::render {
namespace fs = std::filesystem;

std::string default_view(const RunData& run) {
  if (run.render.views.empty()) return "iso";
  std::string v;
  for (const auto& name : run.render.views) v += (v.empty() ? "" : "+") + name;
  return v;
}

// Makes `dir` (and parents) and removes the PNGs of an earlier render there. A chunk of a split
// render (chunks > 1) removes only PNGs that are no frame 000000 … total-1: the others are its
// own or another chunk's, rendered at the same time.
static void prepare_folder(const fs::path& dir, int chunks, size_t total) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw RenderError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    // a frame a killed render left half written (with chunks, it may be another chunk's in progress)
    if (e.path().extension() == ".tmp" && chunks == 1) fs::remove(e.path(), ec);
    if (e.path().extension() != ".png") continue;
    const std::string stem = e.path().stem().string();
    char* end = nullptr;
    const unsigned long k = std::strtoul(stem.c_str(), &end, 10);
    const bool a_frame = stem.size() == 6 && *end == '\0' && k < total;
    if (chunks == 1 || !a_frame) fs::remove(e.path(), ec);
  }
  if (access(dir.c_str(), W_OK) != 0) throw RenderError(dir.string() + ": folder is not writable");
}

// The frames between o.from and o.to, and of those the chunk o.chunk/o.chunks: `first` is the
// place of the chunk's first frame among the `total`. Empty when the chunk has none.
static std::vector<int> chunk_frames(const RunData& run, const RenderOptions& o, size_t& first, size_t& total) {
  std::vector<int> frames;
  for (int f = 0; f < run.frames(); ++f)
    if (run.time(f) >= o.from - 1e-9 && run.time(f) <= o.to + 1e-9) frames.push_back(f);
  if (frames.empty()) throw InputError("no frames between --from and --to (the run has t = 0 .. " +
                                       std::to_string(run.time(run.frames() - 1)) + ")");
  if (o.chunks < 1 || o.chunk < 1 || o.chunk > o.chunks)
    throw InputError("--chunk " + std::to_string(o.chunk) + "/" + std::to_string(o.chunks) + ": expected k/n with 1 <= k <= n");
  total = frames.size();
  first = (size_t(o.chunk) - 1) * total / size_t(o.chunks);
  const size_t last = size_t(o.chunk) * total / size_t(o.chunks);
  if (first == last && !o.quiet)   // more chunks than frames: this one has none
    std::fprintf(stderr, "render: chunk %d/%d has no frames (%zu in all)\n", o.chunk, o.chunks, total);
  return std::vector<int>(frames.begin() + long(first), frames.begin() + long(last));
}

// What made these frames: pixels depend on the Mesa build.
static void write_render_info(const fs::path& out_root, const GlRenderer& gl, const RenderReport& report, int width,
                              int height, size_t total, int chunks) {
  const char* lp = std::getenv("LP_NUM_THREADS");
  const char* driver = std::getenv("GALLIUM_DRIVER");
  const nlohmann::json info = {{"renderer", gl.context().renderer}, {"gl_version", gl.context().version},
                               {"backend", gl.context().backend()}, {"size", {width, height}}, {"views", report.views},
                               {"frames", int(total)}, {"chunks", chunks}, {"LP_NUM_THREADS", lp ? lp : ""},
                               {"GALLIUM_DRIVER", driver ? driver : ""}};
  std::ofstream f(out_root / "render_info.json");
  f << info.dump(1) << "\n";
  f.close();
  if (!f) throw RenderError((out_root / "render_info.json").string() + ": write failed (disk full?)");
}

RenderReport render_frames(const RunData& run, const RenderOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  RenderReport report;
  const int width = o.width > 0 ? o.width : run.render.width;
  const int height = o.height > 0 ? o.height : run.render.height;
  if (width < 8 || height < 8 || width > 8192 || height > 8192)
    throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range 8..8192");
  report.views = o.views.empty() ? std::vector<std::string>{default_view(run)} : o.views;
  std::vector<std::vector<std::string>> panels;
  for (const auto& v : report.views) panels.push_back(split_view(v));

  size_t first = 0, total = 0;
  const std::vector<int> frames = chunk_frames(run, o, first, total);
  if (frames.empty()) return report;

  // One scene per view: a view's camera may set its own deformation factor (view_magnify).
  MeshLibrary meshes;
  std::vector<std::unique_ptr<SceneBuilder>> scenes;
  for (const auto& v : report.views) {
    SceneOptions so;
    so.magnify = view_magnify(run, v, o.magnify);
    so.show_joints = o.show_joints.value_or(run.render.show_joints);
    so.show_forces = o.show_forces.value_or(run.render.show_forces);
    so.force_scale = o.force_scale ? o.force_scale : run.render.force_scale;
    scenes.push_back(std::make_unique<SceneBuilder>(run, meshes, so));
  }
  // Check the cameras before any work (unknown view names are bad arguments).
  for (size_t v = 0; v < panels.size(); ++v)
    for (const auto& name : panels[v]) resolve_camera(name, *scenes[v], frames[0], double(width) / height);

  GlRenderer gl;
  const fs::path out_root = o.out_dir.empty() ? run.dir / "frames" : o.out_dir;
  PngWriter writer;
  Image scratch;
  for (size_t v = 0; v < report.views.size(); ++v) {
    const SceneBuilder& scene = *scenes[v];
    FrameRenderer renderer(gl, scene);
    FrameStyle style = run_style(scene, view_magnify(run, report.views[v], o.magnify));
    style.overlay = o.overlay;
    style.wireframe = o.wireframe.value_or(run.render.wireframe);
    const fs::path folder = out_root / report.views[v];
    if (o.write_png) prepare_folder(folder, o.chunks, total);
    report.folders.push_back(folder);
    Progress progress("render " + report.views[v], int(frames.size()), o.quiet);
    // Frames in flight: frame k is drawn (scene building, vertex work and binning on this thread)
    // while llvmpipe's threads rasterize frame k-1, then frame k-2 is read back.
    const size_t lag = FrameRenderer::kInFlight - 1;
    for (size_t k = 0; k < frames.size() + lag; ++k) {
      if (k < frames.size()) renderer.submit(frames[k], panels[v], width, height, style);
      if (k < lag) continue;
      Image* img = o.write_png ? writer.acquire() : &scratch;
      renderer.collect(*img);
      if (o.write_png) {
        char name[32];
        std::snprintf(name, sizeof name, "%06zu.png", first + k - lag);
        writer.submit(img, folder / name);
      }
      progress.update(int(k - lag + 1));
      if (interrupt_requested()) {  // SIGINT/SIGTERM: the frames so far are complete on disk
        writer.finish();
        throw Interrupted("render " + report.views[v] + " interrupted by " + interrupt_signal_name() + " after " +
                          std::to_string(k - lag + 1) + " of " + std::to_string(frames.size()) + " frames (" +
                          folder.string() + ")");
      }
    }
    writer.finish();
    progress.finish();
  }
  report.frames = int(frames.size());
  if (o.write_png && o.chunk == 1) write_render_info(out_root, gl, report, width, height, total, o.chunks);
  FrameScene probe;
  scenes[0]->build(frames[0], probe);
  for (const auto& it : probe.items) report.triangles += long(meshes.mesh(it.mesh).triangles());
  report.triangles *= long(panels.empty() ? 1 : panels[0].size());
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet && run.status == "failed")
    std::fprintf(stderr, "note: the simulation failed part-way (%s); rendered the %d frames it wrote\n",
                 run.error.c_str(), run.frames());
  return report;
}

}  // namespace gimbal::render
