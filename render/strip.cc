#include "render/strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.h"
#include "render/frames.h"
#include "render/view.h"

namespace gimbal::render {
namespace fs = std::filesystem;

std::vector<int> snapshot_frames(const RunData& run, const std::vector<double>& times, int count) {
  std::vector<int> out;
  const int n = run.frames();
  if (!times.empty()) {
    for (double t : times) {
      if (t < run.time(0) - 1e-9 || t > run.time(n - 1) + 1e-9) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "time %g is outside the run (t = %g .. %g)", t, run.time(0), run.time(n - 1));
        throw InputError(buf);
      }
      int best = 0;
      for (int f = 1; f < n; ++f)
        if (std::abs(run.time(f) - t) < std::abs(run.time(best) - t)) best = f;
      out.push_back(best);
    }
    return out;
  }
  if (count < 1) throw InputError("--count must be at least 1");
  count = std::min(count, n);
  for (int k = 0; k < count; ++k)
    out.push_back(count == 1 ? 0 : int(std::lround(double(k) * (n - 1) / (count - 1))));
  return out;
}

void strip_grid(int n, int& rows, int& columns) {
  if (rows > 0 && columns > 0) {
    if (rows * columns < n)
      throw InputError("--grid " + std::to_string(rows) + "x" + std::to_string(columns) + " holds " +
                       std::to_string(rows * columns) + " tiles, not the " + std::to_string(n) + " snapshots");
    return;
  }
  columns = n <= 6 ? n : int(std::ceil(std::sqrt(double(n))));
  rows = (n + columns - 1) / columns;
}

StripLayout strip_layout(int n, int rows, int columns, int tile_w, int tile_h, int margin, int label_height,
                         int caption_height) {
  StripLayout l;
  const int row_h = tile_h + label_height + margin;
  l.width = margin + columns * (tile_w + margin);
  l.height = margin + rows * row_h + (caption_height > 0 ? caption_height + margin : 0);
  for (int i = 0; i < n; ++i) {
    Viewport vp;
    vp.x = margin + (i % columns) * (tile_w + margin);
    vp.y = margin + (i / columns) * row_h;
    vp.width = tile_w;
    vp.height = tile_h;
    l.tiles.push_back(vp);
    l.label_x.push_back(vp.x + tile_w / 2);
    l.label_y.push_back(vp.y + tile_h + margin / 2);
  }
  l.caption_y = margin + rows * row_h;
  return l;
}

namespace {

// The strip's tiles with their labels and the caption under them.
Image compose_strip(const RunData& run, FrameRenderer& renderer, const std::vector<int>& frames, const std::string& view,
                    int tw, int th, const FrameStyle& style, const StripOptions& o) {
  const StripSetting& st = run.render.strip;
  int rows = o.rows > 0 ? o.rows : st.rows, columns = o.rows > 0 ? o.columns : st.columns;
  const int n = int(frames.size());
  strip_grid(n, rows, columns);
  std::vector<std::string> labels;
  if (o.labels) labels = *o.labels;
  else for (int f : frames) labels.push_back(time_label(run.time(f)));
  if (!labels.empty() && int(labels.size()) != n)
    throw InputError("--labels: " + std::to_string(labels.size()) + " labels for " + std::to_string(n) + " snapshots");
  const std::string caption = o.caption.value_or(st.caption);
  const int scale = std::max(1, th / 135), cscale = scale + 1;
  const StripLayout layout = strip_layout(n, rows, columns, tw, th, 6 * scale, labels.empty() ? 0 : text_height(scale) + 2 * scale,
                                          caption.empty() ? 0 : text_height(cscale));
  if (layout.width > 16384 || layout.height > 16384)
    throw InputError("a strip of " + std::to_string(layout.width) + "x" + std::to_string(layout.height) +
                     " pixels is too large (16384 at most): use --grid RxC or a smaller --size");
  Image out(layout.width, layout.height, 3, 255);
  Image tile;
  const uint8_t ink[3] = {20, 20, 24};
  for (int i = 0; i < n; ++i) {
    renderer.render(frames[size_t(i)], {view}, tw, th, style, tile);
    blit(out, tile, layout.tiles[size_t(i)].x, layout.tiles[size_t(i)].y);
    if (!labels.empty())
      draw_text(out, layout.label_x[size_t(i)] - text_width(labels[size_t(i)], scale) / 2, layout.label_y[size_t(i)],
                labels[size_t(i)], scale, ink);
  }
  if (!caption.empty()) draw_text(out, (layout.width - text_width(caption, cscale)) / 2, layout.caption_y, caption, cscale, ink);
  if (!style.caption.empty())
    draw_label(out, layout.tiles[0].x + 4 * scale, layout.tiles[0].y + 4 * scale, style.caption, scale);
  return out;
}

// The base (background and ground), then each pose, oldest first, fainter when older; every
// pose through the camera of the last snapshot (a follow camera would otherwise mix viewpoints).
Image compose_ghost(const RunData& run, FrameRenderer& renderer, const std::vector<int>& frames, const std::string& view,
                    int w, int h, FrameStyle style) {
  Image out;
  style.camera_frame = frames.back();
  FrameStyle base = style;
  base.bodies = false;
  renderer.render(frames.back(), {view}, w, h, base, out);
  FrameStyle pose = style;
  pose.transparent = true;
  Image layer;
  for (size_t i = 0; i < frames.size(); ++i) {
    renderer.render(frames[i], {view}, w, h, pose, layer);
    const float opacity = frames.size() == 1 ? 1.f : 0.25f + 0.75f * float(i) / float(frames.size() - 1);
    composite_over(out, layer, opacity);
  }
  const int s = std::max(1, (h + 160) / 320);
  char label[160];
  std::snprintf(label, sizeof label, "t = %.2f..%.2f s, %zu poses%s%s", run.time(frames.front()), run.time(frames.back()),
                frames.size(), style.caption.empty() ? "" : ", ", style.caption.c_str());
  draw_label(out, 4 * s, 4 * s, label, s);
  draw_label(out, w - 4 * s - text_width(run.name, s) - 4 * s, 4 * s, run.name, s);
  return out;
}

}  // namespace

fs::path make_strip(const RunData& run, const StripOptions& o) {
  const StripSetting& st = run.render.strip;
  const bool own_times = !o.times.empty() || o.count;   // the command line overrides render.strip
  const std::vector<int> frames =
      snapshot_frames(run, own_times ? o.times : st.times, own_times ? o.count.value_or(5) : st.count);
  const std::string view = !o.view.empty() ? o.view : !st.view.empty() ? st.view : split_view(default_view(run))[0];
  int tw = o.tile_width, th = o.tile_height;
  if (tw <= 0 || th <= 0) {
    th = 270;
    tw = int(std::lround(double(run.render.width) * th / run.render.height)) & ~1;
  }
  MeshLibrary meshes;
  SceneOptions so;
  so.magnify = view_magnify(run, view, o.magnify);
  so.show_joints = run.render.show_joints;
  so.show_forces = run.render.show_forces && !o.ghost;
  so.force_scale = o.force_scale ? o.force_scale : run.render.force_scale;
  so.trails = !o.ghost;
  const SceneBuilder scene(run, meshes, so);
  resolve_camera(view, scene, frames[0], double(tw) / th);   // bad view names fail before rendering
  GlRenderer gl;
  FrameRenderer renderer(gl, scene);
  FrameStyle style = run_style(scene, so.magnify);
  style.overlay = false;
  const Image out = !o.ghost ? compose_strip(run, renderer, frames, view, tw, th, style, o)
                             : compose_ghost(run, renderer, frames, view, o.tile_width > 0 ? o.tile_width : run.render.width,
                                             o.tile_height > 0 ? o.tile_height : run.render.height, style);
  const fs::path file = !o.output.empty() ? o.output : run.dir / (o.ghost ? "ghost.png" : "strip.png");
  if (!file.parent_path().empty() && !fs::is_directory(file.parent_path()))
    throw RenderError(file.parent_path().string() + ": no such folder");
  write_png(file, out);
  return file;
}

}  // namespace gimbal::render
