#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/diagnostics.h"
#include "common/errors.h"
#include "common/run_format.h"
#include "render/overlay.h"

namespace gimbal::render {

std::vector<std::string> split_view(const std::string& view) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t plus = view.find('+', start);
    out.push_back(view.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (out.back().empty()) throw InputError("empty view name in \"" + view + "\"");
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return out;
}

double view_magnify(const RunData& run, const std::string& view, std::optional<double> command_line) {
  if (command_line) return *command_line;
  for (const std::string& panel : split_view(view)) {
    const auto it = run.render.cameras.find(panel);
    if (it != run.render.cameras.end() && it->second.magnify) return *it->second.magnify;
  }
  return run.render.magnify;
}

std::vector<std::string> known_views(const RunData& run) {
  std::vector<std::string> out = run_format::view_presets();
  for (const auto& [name, c] : run.render.cameras) {
    out.push_back(name);
    if (is_preset(name)) out.push_back(run_format::kPresetPrefix + name);
  }
  return out;
}

Camera resolve_camera(const std::string& name, const SceneBuilder& scene, int frame, double aspect) {
  const RunData& run = scene.run();
  const std::string prefix = run_format::kPresetPrefix;
  const bool forced = name.rfind(prefix, 0) == 0;
  const std::string bare = forced ? name.substr(prefix.size()) : name;
  const auto it = forced ? run.render.cameras.end() : run.render.cameras.find(name);
  if (it == run.render.cameras.end()) {
    if (!is_preset(bare)) {
      std::string known;
      for (const auto& k : known_views(run)) known += (known.empty() ? "" : ", ") + k;
      throw InputError("unknown view \"" + name + "\" (known: " + known + ")" + did_you_mean(name, known_views(run)));
    }
    return scene.preset(bare, aspect);
  }
  const CameraSetting& spec = it->second;
  Camera cam;
  cam.fov = spec.fov;
  cam.up = spec.up ? spec.up->normalized() : run.up;
  if (spec.follow.empty()) {
    cam.eye = spec.position;
    cam.target = spec.target;
  } else {
    // Offsets in global axes: the camera follows the body's CM, it does not turn with it.
    const Vec3 r = scene.poses().pose(spec.follow, frame).r;
    cam.target = r + spec.target_offset;
    cam.eye = r + spec.offset;
  }
  if ((cam.eye - cam.target).norm() < 1e-12) cam.eye = cam.target + run.up;
  if (cam.forward().cross(cam.up).norm() < 1e-9) cam.up = cam.forward().unitOrthogonal();
  fit_clip_planes(cam, scene.view_bounds());
  return cam;
}

bool shadows_for(const SceneBuilder& scene) {
  const RenderSettings& rs = scene.run().render;
  if (rs.shadows != ShadowMode::kAuto) return rs.shadows == ShadowMode::kOn;
  FrameScene fs;
  scene.build(0, fs);
  long triangles = 0;
  for (const auto& it : fs.items) triangles += long(scene.meshes().mesh(it.mesh).triangles());
  return triangles <= kAutoShadowTriangles;
}

FrameStyle run_style(const SceneBuilder& scene, double magnify) {
  const RunData& run = scene.run();
  FrameStyle style;
  style.wireframe = run.render.wireframe;
  style.shadows = shadows_for(scene);
  style.ground = run.render.ground;
  style.background = run.render.background;
  if (!run.flexible.empty() && magnify != 1) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "deformation x%g", magnify);
    style.caption = buf;
  }
  return style;
}

std::string time_label(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.3f s", std::abs(t) < 5e-4 ? 0.0 : t);
  return buf;
}

FrameRenderer::FrameRenderer(GlRenderer& gl, const SceneBuilder& scene)
    : gl_(&gl), scene_(&scene), ground_(ground_for(scene)) {}

FrameRenderer::~FrameRenderer() {
  for (int i = 0; i < pending_count_; ++i) gl_->discard(pending_[(pending_first_ + i) % kInFlight].slot);
}

void FrameRenderer::render(int frame, const std::vector<std::string>& panels, int width, int height,
                           const FrameStyle& style, Image& out) {
  if (pending_count_ > 0) throw RenderError("renderer: render() with submitted frames not collected");
  submit(frame, panels, width, height, style);
  collect(out);
}

void FrameRenderer::submit(int frame, const std::vector<std::string>& panels, int width, int height,
                           const FrameStyle& style) {
  if (pending_count_ == kInFlight) throw RenderError("renderer: too many frames submitted and not collected");
  if (pending_count_ > 0 && (width != gl_->width() || height != gl_->height()))
    throw RenderError("renderer: frame size changed with frames in flight");
  gl_->set_size(width, height);
  scene_->build(frame, frame_scene_);
  gl_->upload(scene_->meshes());
  ViewStyle vs;
  vs.wireframe = style.wireframe;
  vs.shadows = style.shadows;
  vs.transparent = style.transparent;
  vs.ground = style.ground;
  vs.bodies = style.bodies;
  vs.background = style.background;
  gl_->clear(vs);
  Pending& p = pending_[(pending_first_ + pending_count_) % kInFlight];
  const int n = int(panels.size());
  const int gap = n > 1 ? std::max(2, width / 320) : 0;
  p.viewports.clear();
  p.cameras.resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    Viewport vp;
    vp.x = i * (width + gap) / n;
    vp.width = (i + 1) * (width + gap) / n - gap - vp.x;
    vp.y = 0;
    vp.height = height;
    p.viewports.push_back(vp);
    const int camera_frame = style.camera_frame >= 0 ? style.camera_frame : frame;
    p.cameras[size_t(i)] = resolve_camera(panels[i], *scene_, camera_frame, double(vp.width) / vp.height);
    gl_->draw(frame_scene_, p.cameras[size_t(i)], vp, ground_, vs);
  }
  p.slot = gl_->end_frame();
  p.resolved = false;
  p.time = frame_scene_.time;
  p.panels = &panels;
  p.style = &style;
  ++pending_count_;
  // The frame before: rasterized while this one was drawn (or nearly), resolved now.
  if (pending_count_ > 1) {
    Pending& before = pending_[(pending_first_ + pending_count_ - 2) % kInFlight];
    if (!before.resolved) {
      gl_->resolve(before.slot);
      before.resolved = true;
    }
  }
}

void FrameRenderer::collect(Image& out) {
  if (pending_count_ == 0) throw RenderError("renderer: collect() without a submitted frame");
  Pending& p = pending_[pending_first_];
  pending_first_ = (pending_first_ + 1) % kInFlight;
  --pending_count_;
  const FrameStyle& style = *p.style;
  if (!p.resolved) gl_->resolve(p.slot);
  p.resolved = false;
  gl_->read(p.slot, out, style.transparent ? 4 : 3);
  out.time = p.time;
  if (!style.overlay) return;
  const int width = out.width, height = out.height, n = int(p.panels->size());
  const int scale = std::max(1, (height + 160) / 320);  // 1 up to 479 pixels, 2 at 720, 3 at 1080
  const int margin = 4 * scale;
  std::string stamp = time_label(p.time);
  if (!style.caption.empty()) stamp += "   " + style.caption;
  draw_label(out, margin, margin, stamp, scale);
  const std::string& name = scene_->run().name;
  draw_label(out, width - margin - text_width(name, scale) - 4 * scale, margin, name, scale);
  if (n > 1)
    for (int i = 0; i < n; ++i)
      draw_label(out, p.viewports[i].x + margin, height - margin - text_height(scale), (*p.panels)[i], scale);
  if (scene_->force_scale() > 0)
    for (int i = 0; i < n; ++i) {
      const Viewport& vp = p.viewports[size_t(i)];
      const double px_per_newton = p.cameras[size_t(i)].pixels_per_metre(vp.height) * scene_->force_scale();
      draw_force_legend(out, vp.x, vp.y, vp.width, vp.height, px_per_newton, scale);
    }
}

}  // namespace gimbal::render
