// Render benchmark (not a test): frames per second at 1280x720 with ~100k triangles.
//   gimbal_render_bench RUN_DIR [frames]
// writes a run directory (100 bodies, 960-triangle spheres, `frames` frames) to RUN_DIR, then times
//   1. render_frames with PNGs written (the code of `gimbal render`, PNG writing on a 2nd thread),
//   2. render_frames without PNGs (draw, resolve, read back, overlay),
//   3. a bare program on the same context kind: the same triangles in one static buffer, one
//      Lambert shader, 4x MSAA FBO, blit, glReadPixels; no scene building, shadows or overlay;
//   4. gimbal diff of the frames of 1. against a copy of them (every pair decoded and compared).
// The GL backend is GIMBAL_GL's (render/gl_context.h).
// Results: bench/render/results.md.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/diff.h"
#include "render/draw_list.h"
#include "render/frames.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/primitives.h"

namespace fs = std::filesystem;
using namespace gimbal::render;

namespace {

constexpr int kW = 1280, kH = 720, kGrid = 10;

void write_run(const fs::path& dir, int frames, const std::string& extra_render) {
  fs::create_directories(dir);
  std::ofstream m(dir / "model.json");
  m << "{\"format\": \"gimbal-model/1\", \"name\": \"bench-100k\", \"up\": [0, 0, 1],\n"
       "\"simulation\": {\"frame_rate\": 30}, \"joints\": [], \"forces\": [],\n"
       "\"render\": {\"size\": [1280, 720], \"views\": [\"iso\"]" << extra_render << "}, \"bodies\": [\n";
  for (int i = 0; i < kGrid * kGrid; ++i)
    m << (i ? ",\n" : "") << "{\"name\": \"b" << i << "\", \"visual\": [{\"shape\": \"sphere\", \"radius\": 0.35}]}";
  m << "]}\n";
  std::ofstream t(dir / "trajectory.csv");
  t << "t";
  for (int i = 0; i < kGrid * kGrid; ++i) t << ",b" << i << ".x,b" << i << ".y,b" << i << ".z,b" << i << ".e0,b" << i
                                            << ".e1,b" << i << ".e2,b" << i << ".e3";
  t << "\n";
  for (int f = 0; f < frames; ++f) {
    const double time = f / 30.0;
    t << time;
    for (int i = 0; i < kGrid * kGrid; ++i) {
      const double x = i % kGrid, y = i / kGrid;
      const double z = 0.4 + 0.3 * std::abs(std::sin(2.0 * time + 0.37 * i));
      const double a = 0.5 * time + 0.1 * i;
      t << "," << x << "," << y << "," << z << "," << std::cos(a / 2) << ",0,0," << std::sin(a / 2);
    }
    t << "\n";
  }
}

double cpu_seconds() {  // all threads of the process (llvmpipe's and the PNG writer's included)
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

unsigned shader(GLenum type, const char* src) {
  const unsigned s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  return s;
}

// The bare program: the same triangles (frame 0's world positions), drawn `frames` times.
double bare(const RunData& run, int frames, long* triangles, double* cpu) {
  MeshLibrary meshes;
  const SceneBuilder scene(run, meshes, {});
  FrameScene fs0;
  scene.build(0, fs0);
  std::vector<float> v;
  for (const DrawItem& it : fs0.items) {
    const TriMesh& m = meshes.mesh(it.mesh);
    for (uint32_t idx : m.indices) {
      const glm::vec4 p = it.model * glm::vec4(m.positions[idx], 1.0f);
      const glm::vec3 n = glm::normalize(glm::mat3(it.model) * m.normals[idx]);
      v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
  }
  *triangles = long(v.size() / 18);
  auto ctx = create_headless_context();
  unsigned fbo, rb[2], rfbo, rrb, vao, vbo;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, kW, kH);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, kW, kH);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  glGenFramebuffers(1, &rfbo);
  glGenRenderbuffers(1, &rrb);
  glBindRenderbuffer(GL_RENDERBUFFER, rrb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kW, kH);
  glBindFramebuffer(GL_FRAMEBUFFER, rfbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rrb);
  const unsigned prog = glCreateProgram();
  glAttachShader(prog, shader(GL_VERTEX_SHADER, "#version 330 core\nlayout(location=0) in vec3 p;layout(location=1) in vec3 n;"
                                                "uniform mat4 vp;out vec3 vn;void main(){vn=n;gl_Position=vp*vec4(p,1);}"));
  glAttachShader(prog, shader(GL_FRAGMENT_SHADER, "#version 330 core\nin vec3 vn;out vec4 c;void main(){float d=max(dot(normalize(vn),"
                                                  "normalize(vec3(0.3,-0.5,1))),0.);c=vec4(vec3(0.2+0.7*d),1);}"));
  glLinkProgram(prog);
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * 4), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
  const Camera cam = preset_camera("iso", scene.framing(), run.up, double(kW) / kH);
  const glm::mat4 vp = cam.projection(double(kW) / kH) * cam.view();
  std::vector<unsigned char> pixels(size_t(kW) * kH * 3);
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "vp"), 1, GL_FALSE, glm::value_ptr(vp));
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  for (int f = 0; f < frames; ++f) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, kW, kH);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 6));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, rfbo);
    glBlitFramebuffer(0, 0, kW, kH, 0, 0, kW, kH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, rfbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kW, kH, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  }
  *cpu = cpu_seconds() - c0;
  return seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s RUN_DIR [frames=300] [extra render settings, e.g. '\"shadows\": true']\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1];
  const int frames = argc > 2 ? std::atoi(argv[2]) : 300;
  const std::string extra = argc > 3 ? std::string(", ") + argv[3] : std::string();
  write_run(dir, frames, extra);
  const RunData run = read_run(dir);

  RenderOptions o;
  o.quiet = true;
  o.width = kW;
  o.height = kH;
  const char* only = std::getenv("BENCH_ONLY");   // png | nopng | bare | diff: one measurement
  auto want = [&](const char* m) { return !only || std::string(only) == m; };
  std::printf("scene: %d frames at %dx%d, LP_NUM_THREADS=%s, GIMBAL_GL=%s\n", frames, kW, kH,
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(default)",
              std::getenv("GIMBAL_GL") ? std::getenv("GIMBAL_GL") : "(auto)");
  auto row = [&](const char* what, double wall, double cpu) {
    std::printf("%-34s %7.2f s wall %6.1f frames/s   %7.2f s CPU (%.1f ms/frame)\n", what, wall, frames / wall, cpu,
                1e3 * cpu / frames);
  };
  if (want("png")) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const RenderReport r = render_frames(run, o);
    row("render_frames, PNGs written", seconds_since(t0), cpu_seconds() - c0);
    std::printf("  (%ld triangles per frame)\n", r.triangles);
  }
  if (want("nopng")) {
    o.write_png = false;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    render_frames(run, o);
    row("render_frames, no PNGs", seconds_since(t0), cpu_seconds() - c0);
  }
  if (want("bare")) {
    long tris = 0;
    double cpu = 0;
    const double wall = bare(run, frames, &tris, &cpu);
    row("bare GL draw + read back", wall, cpu);
    std::printf("  (%ld triangles per frame)\n", tris);
  }
  if (want("diff") && fs::is_directory(dir / "frames" / "iso")) {
    // gimbal diff of the rendered frames against a copy: every pair read, paired by time, compared.
    const fs::path copy = dir / "frames-copy";
    fs::remove_all(copy);
    fs::copy(dir / "frames", copy, fs::copy_options::recursive);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const DiffReport d = diff_paths(dir / "frames", copy, DiffOptions{}, {}, true);
    const double wall = seconds_since(t0), cpu = cpu_seconds() - c0;
    std::printf("%-34s %7.2f s wall %6.1f pairs/s    %7.2f s CPU (%zu pairs, %d differ)\n", "diff of the frame pairs", wall,
                double(d.images.size()) / wall, cpu, d.images.size(), d.failed());
  }
  return 0;
}
