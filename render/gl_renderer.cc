#include "render/gl_renderer.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/errors.h"
#include "render/gl_api.h"

namespace gimbal::render {
namespace {

constexpr int kShadowSize = 2048;

// The mesh shaders come in two variants: with shadows (SHADOWS defined) and without, which saves
// the light-space varying (llvmpipe interpolates every varying of every fragment).
const char* kMeshVs = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal;
uniform mat4 u_view_proj;
uniform mat4 u_light_vp;
out vec3 v_normal;
#ifdef SHADOWS
out vec4 v_light;
#endif
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_normal = u_normal * a_normal;
#ifdef SHADOWS
  v_light = u_light_vp * w;
#endif
  gl_Position = u_view_proj * w;
}
)";

// Shared lighting: directional light with a 3x3 PCF shadow lookup, hemispheric ambient.
const char* kLightingGlsl = R"(
uniform vec3 u_light_dir;      // towards the light, unit
uniform vec3 u_up;
uniform vec3 u_half;           // Blinn-Phong half vector of the light and a viewer at infinity
uniform sampler2DShadow u_shadow;
uniform int u_use_shadow;
uniform float u_texel;
uniform float u_bias;
float shadow_factor(vec4 lp) {
  if (u_use_shadow == 0) return 1.0;
  vec3 p = lp.xyz / lp.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // 4 bilinear comparisons (each already a 2x2 PCF with GL_LINEAR): a soft 3x3-texel footprint.
  float s = 0.0;
  for (int i = 0; i < 4; ++i) {
    vec2 o = vec2(float(i & 1) - 0.5, float(i >> 1) - 0.5) * u_texel;
    s += texture(u_shadow, vec3(p.xy + o, p.z - u_bias));
  }
  return 0.25 * s;
}
)";

// Viewer at infinity (one half vector per draw): no world-position varying and two normalizes
// less per fragment; x^40 by squaring instead of pow (exp2/log2 polynomials on llvmpipe). The key
// light casts the shadows; the fill (from the other side, weaker) and the rim term (at
// silhouettes, where the surface turns away from the viewer) come with the camera too.
const char* kMeshFs = R"(
in vec3 v_normal;
#ifdef SHADOWS
in vec4 v_light;
#endif
uniform vec4 u_color;
uniform vec3 u_fill_dir;
uniform vec3 u_view_dir;       // towards the viewer
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
#ifdef SHADOWS
  float sh = shadow_factor(v_light);
#else
  float sh = 1.0;
#endif
  float key = max(dot(n, u_light_dir), 0.0) * sh;
  float fill = max(dot(n, u_fill_dir), 0.0);
  float rim = 1.0 - max(dot(n, u_view_dir), 0.0);
  rim = rim * rim * rim;
  float s1 = max(dot(n, u_half), 0.0);
  float s5 = s1 * s1;
  s5 *= s5 * s1;
  float s10 = s5 * s5, s20 = s10 * s10;
  float spec = s20 * s20 * 0.22 * sh;
  float hemi = 0.5 + 0.5 * dot(n, u_up);
  vec3 ambient = mix(vec3(0.26, 0.25, 0.24), vec3(0.40, 0.42, 0.45), hemi);
  vec3 c = u_color.rgb * (ambient + 0.66 * key * vec3(1.0, 0.98, 0.95) + 0.24 * fill * vec3(0.93, 0.96, 1.0)) +
           vec3(spec + 0.10 * rim);
  c = min(c, vec3(1.0));
  frag = vec4(c * u_color.a, u_color.a);
}
)";

const char* kDepthVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_light_vp;
void main() { gl_Position = u_light_vp * u_model * vec4(a_pos, 1.0); }
)";
const char* kDepthFs = R"(#version 330 core
void main() {}
)";

const char* kGroundVs = R"(
layout(location = 0) in vec2 a_uv;    // -1..1
uniform vec3 u_centre;
uniform vec3 u_axis_u;
uniform vec3 u_axis_v;
uniform float u_extent;
uniform mat4 u_view_proj;
uniform mat4 u_light_vp;
out vec2 v_q;
#ifdef SHADOWS
out vec4 v_light;
#endif
void main() {
  v_q = a_uv * u_extent;
  vec3 world = u_centre + v_q.x * u_axis_u + v_q.y * u_axis_v;
#ifdef SHADOWS
  v_light = u_light_vp * vec4(world, 1.0);
#endif
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";
const char* kGroundFs = R"(
in vec2 v_q;
#ifdef SHADOWS
in vec4 v_light;
#endif
uniform float u_spacing;
uniform vec3 u_horizon;
uniform vec2 u_eye_q;          // the camera over the ground, in plane coordinates
uniform float u_fade_start;
uniform float u_fade_end;
out vec4 frag;
float line(vec2 q, float spacing, float width) {
  vec2 c = q / spacing;
  vec2 fw = fwidth(c);
  vec2 f = abs(fract(c - 0.5) - 0.5) / max(fw * width, vec2(1e-6));
  // Fade lines out where cells get smaller than a few pixels (no moire in the distance).
  float density = clamp(1.5 - 4.0 * max(fw.x, fw.y), 0.0, 1.0);
  return (1.0 - min(min(f.x, f.y), 1.0)) * density;
}
void main() {
  // Fades with the distance from the camera (not from the scene: the camera may stand on it).
  float fade = 1.0 - smoothstep(u_fade_start, u_fade_end, length(v_q - u_eye_q));
  float minor = line(v_q, u_spacing, 1.0);
  float major = line(v_q, 5.0 * u_spacing, 1.6);
  vec3 c = vec3(0.90, 0.90, 0.88);
  c = mix(c, vec3(0.76, 0.76, 0.75), minor * 0.55 * fade);
  c = mix(c, vec3(0.60, 0.60, 0.60), major * 0.7 * fade);
#ifdef SHADOWS
  c *= mix(0.60, 1.0, shadow_factor(v_light));
#endif
  // Opaque, fading into the horizon colour towards its edge (drawn after the bodies: early-z).
  frag = vec4(mix(u_horizon, c, fade), 1.0);
}
)";

const char* kSkyVs = R"(#version 330 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  v_ndc = p;
  gl_Position = vec4(p, 1.0, 1.0);   // at the far plane: drawn last, only where nothing else is
}
)";
// The sky by the elevation of each pixel's view ray: the horizon colour at and below the horizon
// (where the ground, faded, meets it), rising to the zenith colour. An orthographic view along
// the ground sees the plane edge on: below its height is floor, with a line at its edge.
const char* kSkyFs = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inv_view_proj;
uniform vec3 u_up;
uniform vec3 u_top;
uniform vec3 u_horizon;
uniform vec3 u_floor;
uniform float u_ground_h;
uniform int u_floor_band;
out vec4 frag;
void main() {
  vec4 a = u_inv_view_proj * vec4(v_ndc, -1.0, 1.0);
  vec4 b = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 o = a.xyz / a.w;
  vec3 d = normalize(b.xyz / b.w - o);
  vec3 c = mix(u_horizon, u_top, pow(clamp(dot(d, u_up) / 0.3, 0.0, 1.0), 0.6));
  if (u_floor_band == 1) {
    float h = dot(o, u_up) - u_ground_h;
    float w = max(fwidth(h), 1e-12);
    if (h < 0.0) c = mix(u_floor, vec3(0.56, 0.56, 0.56), clamp(1.0 + h / (1.6 * w), 0.0, 1.0));
  }
  frag = vec4(c, 1.0);
}
)";

const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_pos, 1.0); }
)";
const char* kLineFs = R"(#version 330 core
uniform vec4 u_color;
out vec4 frag;
void main() { frag = vec4(u_color.rgb * u_color.a, u_color.a); }
)";

unsigned compile(GLenum type, const std::string& src, const char* name) {
  const GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("GLSL compile error in ") + name + ": " + log);
  }
  return s;
}

unsigned link(const std::string& vs, const std::string& fs, const char* name) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs, name), f = compile(GL_FRAGMENT_SHADER, fs, name);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw RenderError(std::string("GLSL link error in ") + name + ": " + log);
  }
  return p;
}

GLint loc(unsigned prog, const char* name) { return glGetUniformLocation(prog, name); }
glm::vec3 horizon_colour(const Background& b) {
  if (b.kind == Background::kPlain) return glm::vec3(1.0f);
  if (b.kind == Background::kColor) return glm::vec3(float(b.color.x()), float(b.color.y()), float(b.color.z()));
  return glm::vec3(0.96f, 0.97f, 0.98f);
}
glm::vec3 g(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "0x%04x", e);
    throw RenderError(std::string("OpenGL error ") + buf + " in " + where);
  }
}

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
  const std::string header = "#version 330 core\n";
  mesh_prog_ = link(header + "#define SHADOWS 1\n" + kMeshVs, header + "#define SHADOWS 1\n" + kLightingGlsl + kMeshFs,
                    "mesh shader");
  mesh_plain_prog_ = link(header + kMeshVs, header + kLightingGlsl + kMeshFs, "mesh shader (no shadows)");
  depth_prog_ = link(kDepthVs, kDepthFs, "shadow shader");
  ground_prog_ = link(header + "#define SHADOWS 1\n" + kGroundVs, header + "#define SHADOWS 1\n" + kLightingGlsl + kGroundFs,
                      "ground shader");
  ground_plain_prog_ = link(header + kGroundVs, header + kLightingGlsl + kGroundFs, "ground shader (no shadows)");
  sky_prog_ = link(kSkyVs, kSkyFs, "background shader");
  line_prog_ = link(kLineVs, kLineFs, "line shader");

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

void GlRenderer::destroy_targets() {
  if (!marker_fbo_) return;
  for (int i = 0; i < 2; ++i) discard(i);
  glDeleteFramebuffers(2, msaa_fbo_);
  glDeleteFramebuffers(2, resolve_fbo_);
  glDeleteFramebuffers(1, &marker_fbo_);
  glDeleteRenderbuffers(2, msaa_color_);
  glDeleteRenderbuffers(2, msaa_depth_);
  glDeleteRenderbuffers(2, resolve_color_);
  glDeleteRenderbuffers(1, &marker_color_);
  marker_fbo_ = 0;
}

namespace {
unsigned colour_fbo(int width, int height, unsigned& colour) {
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  unsigned fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("OpenGL: resolve framebuffer incomplete");
  return fbo;
}
}  // namespace

void GlRenderer::create_targets() {
  destroy_targets();
  for (int i = 0; i < 2; ++i) {
    glGenRenderbuffers(1, &msaa_color_[i]);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_[i]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    glGenRenderbuffers(1, &msaa_depth_[i]);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_[i]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
    glGenFramebuffers(1, &msaa_fbo_[i]);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[i]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_[i]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_[i]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("OpenGL: multisample framebuffer incomplete");
    resolve_fbo_[i] = colour_fbo(width_, height_, resolve_color_[i]);
  }
  marker_fbo_ = colour_fbo(1, 1, marker_color_);
  slot_ = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[slot_]);
  check_gl("framebuffer set-up");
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

void* GlRenderer::fence_after_marker() {
  // llvmpipe signals a scene's fence a moment before it drops the scene's references to its
  // resources; sampling or mapping one in that moment finishes all queued work. A 1-pixel clear
  // gets a scene of its own, and its fence comes after the previous scene has let go.
  glBindFramebuffer(GL_FRAMEBUFFER, marker_fbo_);
  glClear(GL_COLOR_BUFFER_BIT);
  return glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);   // flushes: the threads start on it
}

int GlRenderer::end_frame() {
  context_->make_current();
  const int slot = slot_;
  if (drawn_[slot]) throw RenderError("renderer: end_frame() twice without drawing");
  drawn_[slot] = fence_after_marker();
  slot_ ^= 1;
  check_gl("end of frame");
  return slot;
}

int GlRenderer::resolve(int slot) {
  context_->make_current();
  if (slot < 0 || slot > 1 || !drawn_[slot]) throw RenderError("renderer: resolve of a slot with nothing drawn");
  if (resolved_[slot]) throw RenderError("renderer: resolve into a slot whose frame was not read");
  const GLsync drawn = static_cast<GLsync>(drawn_[slot]);
  glClientWaitSync(drawn, 0, GL_TIMEOUT_IGNORED);   // else the blit's sampling finishes everything queued
  glDeleteSync(drawn);
  drawn_[slot] = nullptr;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_[slot]);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_[slot]);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  resolved_[slot] = fence_after_marker();
  check_gl("resolve");
  return slot;
}

void GlRenderer::read(int slot, Image& out, int channels) {
  context_->make_current();
  if (slot < 0 || slot > 1 || !resolved_[slot]) throw RenderError("renderer: read of a slot with nothing resolved");
  const GLsync resolved = static_cast<GLsync>(resolved_[slot]);
  glClientWaitSync(resolved, 0, GL_TIMEOUT_IGNORED);
  glDeleteSync(resolved);
  resolved_[slot] = nullptr;
  // The draw framebuffer (which ReadPixels makes llvmpipe's render target) is the marker, not the slot.
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, marker_fbo_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_[slot]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const size_t row = size_t(width_) * channels;
  readback_.resize(row * height_);
  glReadPixels(0, 0, width_, height_, channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, readback_.data());
  check_gl("read back");
  if (out.width != width_ || out.height != height_ || out.channels != channels) out = Image(width_, height_, channels);
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out.pixels[size_t(y) * row], &readback_[size_t(height_ - 1 - y) * row], row);
}

void GlRenderer::discard(int slot) noexcept {
  if (slot < 0 || slot > 1 || (!drawn_[slot] && !resolved_[slot])) return;
  try {
    context_->make_current();
  } catch (...) {
    return;
  }
  for (void** f : {&drawn_[slot], &resolved_[slot]})   // GL keeps the order: later work comes after
    if (*f) {
      glDeleteSync(static_cast<GLsync>(*f));
      *f = nullptr;
    }
}

}  // namespace gimbal::render
