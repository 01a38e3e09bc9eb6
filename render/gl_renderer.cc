#include "render/gl_renderer.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/errors.h"
#include "render/gl_api.h"
#include "render/gl_shaders.h"

namespace gimbal::render {
namespace {

constexpr int kShadowSize = 2048;

GLint loc(unsigned prog, const char* name) { return glGetUniformLocation(prog, name); }
glm::vec3 horizon_colour(const Background& b) {
  if (b.kind == Background::kPlain) return glm::vec3(1.0f);
  if (b.kind == Background::kColor) return glm::vec3(float(b.color.x()), float(b.color.y()), float(b.color.z()));
  return glm::vec3(0.96f, 0.97f, 0.98f);
}
glm::vec3 g(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }


}  // namespace

double nice_grid_spacing(double size) {
  const double raw = std::max(size, 1e-9) / 8;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
}

GroundSpec ground_for(const SceneBuilder& scene) {
  GroundSpec gs;
  gs.up = scene.up().normalized();
  gs.height = scene.ground().height;
  gs.scale = scene.ground().scale;
  gs.spacing = nice_grid_spacing(0.5 * gs.scale);
  gs.envelope = scene.view_bounds();
  return gs;
}

Lights camera_lights(const Camera& camera, const Vec3& up) {
  const Vec3 w = up.normalized();
  auto horizontal = [&](const Vec3& v) { return v - w * v.dot(w); };
  // Towards the viewer along the ground; looking straight down, towards the bottom of the image.
  Vec3 back = horizontal(-camera.forward());
  if (back.norm() < 0.2) back = horizontal(-camera.screen_up());
  back.normalize();
  const Vec3 right = w.cross(back).normalized();   // the viewer's right, on the ground
  Lights l;
  l.key = (0.85 * w + 0.45 * back - 0.35 * right).normalized();
  l.fill = (0.25 * w + 0.55 * back + 0.65 * right).normalized();
  return l;
}

GlRenderer::GlRenderer(const std::string& backend) : context_(create_headless_context(backend)) {
  // llvmpipe and glReadPixels allocate and free multi-megabyte buffers every frame; glibc's default
  // trimming then returns them to the kernel and faults them back in (measured: ~30% of a 720p
  // frame's CPU time). Keep freed memory in the heap instead.
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::min(4, std::max(1, int(max_samples)));
  const GlPrograms programs = link_programs();
  mesh_prog_ = programs.mesh;
  mesh_plain_prog_ = programs.mesh_plain;
  depth_prog_ = programs.depth;
  ground_prog_ = programs.ground;
  ground_plain_prog_ = programs.ground_plain;
  sky_prog_ = programs.sky;
  line_prog_ = programs.line;

  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glGenVertexArrays(1, &quad_vao_);
  glGenBuffers(1, &quad_vbo_);
  glBindVertexArray(quad_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenVertexArrays(1, &empty_vao_);

  // Shadow map: depth texture with comparison, outside = lit.
  glGenTextures(1, &shadow_tex_);
  glBindTexture(GL_TEXTURE_2D, shadow_tex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowSize, kShadowSize, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("OpenGL: shadow-map framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("renderer set-up");
}

GlRenderer::~GlRenderer() {
  context_->make_current();
  destroy_targets();
  for (auto& m : meshes_) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ebo);
  }
  for (auto& [k, t] : trails_) {
    glDeleteVertexArrays(1, &t.first);
    glDeleteBuffers(1, &t.second);
  }
  glDeleteFramebuffers(1, &shadow_fbo_);
  glDeleteTextures(1, &shadow_tex_);
  glDeleteVertexArrays(1, &quad_vao_);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteBuffers(1, &quad_vbo_);
  for (unsigned p : {mesh_prog_, mesh_plain_prog_, ground_plain_prog_, depth_prog_, ground_prog_, sky_prog_, line_prog_}) glDeleteProgram(p);
}

void GlRenderer::set_size(int w, int h) {
  context_->make_current();
  if (w == width_ && h == height_ && marker_fbo_) return;
  if (w < 1 || h < 1 || w > 16384 || h > 16384) throw RenderError("image size out of range");
  width_ = w;
  height_ = h;
  create_targets();
}

void GlRenderer::upload_mesh(const TriMesh& m, GpuMesh& gm) {
  interleaved_.resize(m.positions.size() * 6);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    std::memcpy(&interleaved_[i * 6], &m.positions[i], 12);
    std::memcpy(&interleaved_[i * 6 + 3], &m.normals[i], 12);
  }
  const bool fresh = gm.vao == 0;
  if (fresh) {
    glGenVertexArrays(1, &gm.vao);
    glGenBuffers(1, &gm.vbo);
    glGenBuffers(1, &gm.ebo);
  }
  glBindVertexArray(gm.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gm.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved_.size() * sizeof(float)), interleaved_.data(),
               fresh ? GL_STATIC_DRAW : GL_DYNAMIC_DRAW);
  if (fresh) {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gm.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
  gm.count = int(m.indices.size());
  gm.closed = m.closed;
}

void GlRenderer::upload(const MeshLibrary& lib) {
  context_->make_current();
  if (lib.serial() != library_serial_) {  // another library: its ids mean other meshes
    for (auto& m : meshes_) {
      glDeleteVertexArrays(1, &m.vao);
      glDeleteBuffers(1, &m.vbo);
      glDeleteBuffers(1, &m.ebo);
    }
    meshes_.clear();
    for (auto& [k, t] : trails_) {  // trails belong to the scene of that library too
      glDeleteVertexArrays(1, &t.first);
      glDeleteBuffers(1, &t.second);
    }
    trails_.clear();
    library_serial_ = lib.serial();
  }
  for (int id = 0; id < int(meshes_.size()) && id < lib.size(); ++id)
    if (meshes_[id].version != lib.version(id)) {
      upload_mesh(lib.mesh(id), meshes_[id]);
      meshes_[id].version = lib.version(id);
    }
  for (int id = int(meshes_.size()); id < lib.size(); ++id) {
    GpuMesh gm;
    upload_mesh(lib.mesh(id), gm);
    gm.version = lib.version(id);
    meshes_.push_back(gm);
  }
  glBindVertexArray(0);
  check_gl("mesh upload");
}

unsigned GlRenderer::trail_buffer(const std::vector<glm::vec3>* points) {
  auto it = trails_.find(points);
  if (it != trails_.end()) return it->second.first;
  unsigned vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points->size() * sizeof(glm::vec3)), points->data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  trails_[points] = {vao, vbo};
  return vao;
}

void GlRenderer::clear(const ViewStyle& style) {
  context_->make_current();
  if (drawn_[slot_]) throw RenderError("renderer: frame drawn into a slot whose frame was not resolved");
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[slot_]);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  if (style.transparent) glClearColor(0, 0, 0, 0);
  else glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);   // depth is cleared per viewport in draw()
}

void GlRenderer::render_shadow_map(const FrameScene& scene, const Bounds& bounds, const Vec3& light_dir, const Vec3& up) {
  const Vec3 c = bounds.centre();
  const double r = std::max(bounds.radius(), 1e-6) * 1.05;
  Vec3 lu = up - light_dir * light_dir.dot(up);
  if (lu.norm() < 1e-6) lu = light_dir.unitOrthogonal();
  const glm::mat4 view = glm::lookAt(g(c + light_dir * (2 * r)), g(c), g(lu.normalized()));
  const glm::mat4 proj = glm::ortho(float(-r), float(r), float(-r), float(r), float(0.5 * r), float(3.5 * r));
  light_vp_ = proj * view;
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glViewport(0, 0, kShadowSize, kShadowSize);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glUseProgram(depth_prog_);
  glUniformMatrix4fv(loc(depth_prog_, "u_light_vp"), 1, GL_FALSE, glm::value_ptr(light_vp_));
  const GLint u_model = loc(depth_prog_, "u_model");
  for (const DrawItem& it : scene.items) {
    if (it.mesh == MeshLibrary::kPlane) continue;
    const GpuMesh& m = meshes_[it.mesh];
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(it.model));
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void GlRenderer::draw(const FrameScene& scene, const Camera& camera, const Viewport& vp, const GroundSpec& ground,
                      const ViewStyle& style) {
  context_->make_current();
  const Vec3 up = ground.up.normalized();
  const Lights lights = camera_lights(camera, up);
  const bool shadows = style.shadows && style.bodies && !style.transparent;
  if (shadows) render_shadow_map(scene, ground.envelope, lights.key, up);

  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[slot_]);
  const int gl_y = height_ - vp.y - vp.height;   // GL's origin is bottom-left
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, gl_y, vp.width, vp.height);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  const double aspect = double(vp.width) / vp.height;
  const glm::mat4 view_proj = camera.projection(aspect) * camera.view();

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);   // premultiplied, for translucent items
  const Vec3 half = (lights.key - camera.forward()).normalized();
  auto set_lighting = [&](unsigned prog) {
    glUniform3fv(loc(prog, "u_light_dir"), 1, glm::value_ptr(g(lights.key)));
    glUniform3fv(loc(prog, "u_fill_dir"), 1, glm::value_ptr(g(lights.fill)));
    glUniform3fv(loc(prog, "u_view_dir"), 1, glm::value_ptr(g(-camera.forward())));
    glUniform3fv(loc(prog, "u_up"), 1, glm::value_ptr(g(up)));
    glUniform3fv(loc(prog, "u_half"), 1, glm::value_ptr(g(half)));
    glUniformMatrix4fv(loc(prog, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniformMatrix4fv(loc(prog, "u_light_vp"), 1, GL_FALSE, glm::value_ptr(light_vp_));
    glUniform1i(loc(prog, "u_use_shadow"), shadows ? 1 : 0);
    glUniform1f(loc(prog, "u_texel"), 1.0f / kShadowSize);
    glUniform1f(loc(prog, "u_bias"), 0.0008f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadow_tex_);
    glUniform1i(loc(prog, "u_shadow"), 0);
  };

  if (style.bodies) {
    const unsigned prog = shadows ? mesh_prog_ : mesh_plain_prog_;
    glUseProgram(prog);
    set_lighting(prog);
    draw_bodies(scene, view_proj, vp, style, prog);
  }
  if (ground.enabled && style.ground && !style.transparent) {
    const unsigned gp = shadows ? ground_prog_ : ground_plain_prog_;
    glUseProgram(gp);
    set_lighting(gp);
    draw_ground(camera, ground, horizon_colour(style.background), gp);
  }
  if (!style.transparent) draw_sky(camera, aspect, ground, style);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  check_gl("draw");
}

void GlRenderer::draw_bodies(const FrameScene& scene, const glm::mat4& view_proj, const Viewport& vp,
                             const ViewStyle& style, unsigned prog) {
  const GLint u_model = loc(prog, "u_model"), u_normal = loc(prog, "u_normal"), u_color = loc(prog, "u_color");
  if (style.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  bool culling = false, blending = false;
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (const DrawItem& it : scene.items) {
    const GpuMesh& m = meshes_[it.mesh];
    const bool cull = it.cull && m.closed && !style.wireframe;
    if (cull != culling) {
      if (cull) glEnable(GL_CULL_FACE);
      else glDisable(GL_CULL_FACE);
      culling = cull;
    }
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(it.model)));
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(it.model));
    glUniformMatrix3fv(u_normal, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform4fv(u_color, 1, glm::value_ptr(it.color));
    const bool translucent = it.color.a < 1.0f;
    if (translucent != blending) {
      if (translucent) glEnable(GL_BLEND);
      else glDisable(GL_BLEND);
      blending = translucent;
    }
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  if (scene.trails.empty()) return;
  glUseProgram(line_prog_);
  glUniformMatrix4fv(loc(line_prog_, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
  glLineWidth(std::max(1.0f, float(vp.height) / 300.0f));
  for (const TrailDraw& t : scene.trails) {
    if (t.count < 2) continue;
    glUniform4fv(loc(line_prog_, "u_color"), 1, glm::value_ptr(t.color));
    glBindVertexArray(trail_buffer(t.points));
    glDrawArrays(GL_LINE_STRIP, 0, t.count);
  }
  glLineWidth(1.0f);
}

// The plane under the camera, reaching past where it has faded into the horizon colour (so its
// edge never shows), with grid lines through the world origin. Everything about it follows from
// the camera and the ground placement; nothing from the motion.
void GlRenderer::draw_ground(const Camera& camera, const GroundSpec& ground, const glm::vec3& horizon, unsigned gp) {
  const Vec3 up = ground.up;
  Vec3 right, side;
  scene_axes(up, right, side);
  const Vec3 look = camera.ortho ? camera.target : camera.eye;   // where the fade is measured from
  const double major = 5 * ground.spacing;
  const Vec3 centre = right * (std::round(look.dot(right) / major) * major) +
                      side * (std::round(look.dot(side) / major) * major) + up * ground.height;
  const Vec3 rel = look - centre;
  const Eigen::Vector2d look_q(rel.dot(right), rel.dot(side));
  const Vec3 mid = ground.envelope.centre() - look;
  const double reach = (mid - up * mid.dot(up)).norm();   // to the scene, along the ground
  double fade_start = reach + 1.0 * ground.scale, fade_end = reach + 5.0 * ground.scale;
  if (camera.ortho) {   // the whole view at full strength
    fade_start = reach + 6 * camera.half_height + ground.scale;
    fade_end = 2.5 * fade_start;
  }
  glUniform3fv(loc(gp, "u_centre"), 1, glm::value_ptr(g(centre)));
  glUniform3fv(loc(gp, "u_axis_u"), 1, glm::value_ptr(g(right)));
  glUniform3fv(loc(gp, "u_axis_v"), 1, glm::value_ptr(g(side)));
  glUniform2f(loc(gp, "u_eye_q"), float(look_q.x()), float(look_q.y()));
  glUniform1f(loc(gp, "u_fade_start"), float(fade_start));
  glUniform1f(loc(gp, "u_fade_end"), float(fade_end));
  glUniform1f(loc(gp, "u_extent"), float(look_q.norm() + 1.1 * fade_end + major));
  glUniform1f(loc(gp, "u_spacing"), float(ground.spacing));
  glUniform3fv(loc(gp, "u_horizon"), 1, glm::value_ptr(horizon));
  glDisable(GL_CULL_FACE);
  glBindVertexArray(quad_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 6);
}

// The background last, at the far plane (depth LEQUAL): shaded only where nothing else is.
void GlRenderer::draw_sky(const Camera& camera, double aspect, const GroundSpec& ground, const ViewStyle& style) {
  glm::vec3 top(0.62f, 0.74f, 0.88f);
  const glm::vec3 horizon = horizon_colour(style.background);
  if (style.background.kind != Background::kSky) top = horizon;
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glUseProgram(sky_prog_);
  const glm::mat4 inv = glm::inverse(camera.projection(aspect) * camera.view());
  glUniformMatrix4fv(loc(sky_prog_, "u_inv_view_proj"), 1, GL_FALSE, glm::value_ptr(inv));
  glUniform3fv(loc(sky_prog_, "u_up"), 1, glm::value_ptr(g(ground.up)));
  glUniform3fv(loc(sky_prog_, "u_top"), 1, glm::value_ptr(top));
  glUniform3fv(loc(sky_prog_, "u_horizon"), 1, glm::value_ptr(horizon));
  glUniform3fv(loc(sky_prog_, "u_floor"), 1, glm::value_ptr(glm::vec3(0.90f, 0.90f, 0.88f)));
  glUniform1f(loc(sky_prog_, "u_ground_h"), float(ground.height));
  glUniform1i(loc(sky_prog_, "u_floor_band"), camera.ortho && ground.enabled && style.ground ? 1 : 0);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace gimbal::render
