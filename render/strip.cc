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

StripLayout strip_layout(int n, int tile_w, int tile_h, int margin, int label_height) {
  StripLayout l;
  l.width = margin + n * (tile_w + margin);
  l.height = margin + tile_h + label_height + margin;
  for (int i = 0; i < n; ++i) {
    Viewport vp;
    vp.x = margin + i * (tile_w + margin);
    vp.y = margin;
    vp.width = tile_w;
    vp.height = tile_h;
    l.tiles.push_back(vp);
    l.label_x.push_back(vp.x + tile_w / 2);
  }
  l.label_y = margin + tile_h + margin / 2;
  return l;
}

fs::path make_strip(const RunData& run, const StripOptions& o) {
  const StripSetting& st = run.render.strip;
  const bool own_times = !o.times.empty() || o.count;   // the command line overrides render.strip
  const std::vector<int> frames =
      snapshot_frames(run, own_times ? o.times : st.times, own_times ? o.count.value_or(5) : st.count);
  std::string view = !o.view.empty() ? o.view : !st.view.empty() ? st.view : split_view(default_view(run))[0];
  int tw = o.tile_width, th = o.tile_height;
  if (tw <= 0 || th <= 0) {
    th = 270;
    tw = int(std::lround(double(run.render.width) * th / run.render.height)) & ~1;
  }
  MeshLibrary meshes;
  SceneOptions so;
  so.magnify = o.magnify.value_or(run.render.magnify);
  so.show_joints = run.render.show_joints;
  so.show_forces = run.render.show_forces && !o.ghost;
  so.trails = !o.ghost;
  const SceneBuilder scene(run, meshes, so);
  resolve_camera(view, scene, frames[0], double(tw) / th);   // bad view names fail before rendering
  GlRenderer gl;
  FrameRenderer renderer(gl, scene);
  FrameStyle style;
  style.overlay = false;
  style.wireframe = run.render.wireframe;
  style.shadows = shadows_for(scene);
  style.ground = run.render.ground;
  style.background = run.render.background;
  const int scale = std::max(1, th / 135);
  char caption[96] = "";
  if (!run.flexible.empty() && so.magnify != 1) std::snprintf(caption, sizeof caption, "deformation x%g", so.magnify);

  Image out;
  if (!o.ghost) {
    const StripLayout layout = strip_layout(int(frames.size()), tw, th, 6 * scale, text_height(scale) + 2 * scale);
    out = Image(layout.width, layout.height, 3, 255);
    Image tile;
    for (size_t i = 0; i < frames.size(); ++i) {
      renderer.render(frames[i], {view}, tw, th, style, tile);
      blit(out, tile, layout.tiles[i].x, layout.tiles[i].y);
      const std::string label = time_label(run.time(frames[i]));
      const uint8_t ink[3] = {20, 20, 24};
      draw_text(out, layout.label_x[i] - text_width(label, scale) / 2, layout.label_y, label, scale, ink);
    }
    if (caption[0]) draw_label(out, layout.tiles[0].x + 4 * scale, layout.tiles[0].y + 4 * scale, caption, scale);
  } else {
    // The base (background and ground), then each pose, oldest first, fainter when older.
    const int w = o.tile_width > 0 ? o.tile_width : run.render.width;
    const int h = o.tile_height > 0 ? o.tile_height : run.render.height;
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
    std::snprintf(label, sizeof label, "t = %.2f..%.2f s, %zu poses%s%s", run.time(frames.front()),
                  run.time(frames.back()), frames.size(), caption[0] ? ", " : "", caption);
    draw_label(out, 4 * s, 4 * s, label, s);
    draw_label(out, w - 4 * s - text_width(run.name, s) - 4 * s, 4 * s, run.name, s);
  }
  const fs::path file = !o.output.empty() ? o.output : run.dir / (o.ghost ? "ghost.png" : "strip.png");
  if (!file.parent_path().empty() && !fs::is_directory(file.parent_path()))
    throw RenderError(file.parent_path().string() + ": no such folder");
  write_png(file, out);
  return file;
}

}  // namespace gimbal::render
