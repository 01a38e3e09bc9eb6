#include "render/gl_shaders.h"

#include <cstdio>
#include <string>

#include "common/errors.h"
#include "render/gl_api.h"

namespace gimbal::render {
namespace {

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

}  // namespace

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "0x%04x", e);
    throw RenderError(std::string("OpenGL error ") + buf + " in " + where);
  }
}

GlPrograms link_programs() {
  const std::string header = "#version 330 core\n", shadows = "#define SHADOWS 1\n";
  GlPrograms p;
  p.mesh = link(header + shadows + kMeshVs, header + shadows + kLightingGlsl + kMeshFs, "mesh shader");
  p.mesh_plain = link(header + kMeshVs, header + kLightingGlsl + kMeshFs, "mesh shader (no shadows)");
  p.depth = link(kDepthVs, kDepthFs, "shadow shader");
  p.ground = link(header + shadows + kGroundVs, header + shadows + kLightingGlsl + kGroundFs, "ground shader");
  p.ground_plain = link(header + kGroundVs, header + kLightingGlsl + kGroundFs, "ground shader (no shadows)");
  p.sky = link(kSkyVs, kSkyFs, "background shader");
  p.line = link(kLineVs, kLineFs, "line shader");
  return p;
}

}  // namespace gimbal::render
