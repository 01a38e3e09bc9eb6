// Renders checked without a stored baseline: colours and positions that follow from the scene,
// equivalences between two renders, determinism, and the renderer's set-up (llvmpipe, core GL).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/frames.h"
#include "common/errors.h"
#include "render/draw_elements.h"
#include "render/strip.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
using nlohmann::json;

json front_camera() {
  return {{"size", {160, 120}},
          {"views", {"cam"}},
          {"cameras", {{"cam", {{"position", {0, -3, 0}}, {"target", {0, 0, 0}}, {"up", {0, 0, 1}}, {"fov", 40}}}}}};
}
// The centroid (x, y) of the pixels that are clearly red.
Eigen::Vector2d red_centroid(const Image& img, int* count = nullptr) {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) {
        sum += Eigen::Vector2d(x, y);
        ++n;
      }
    }
  if (count) *count = n;
  return n ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(GlRender, ContextIsLlvmpipeCoreProfile) {
  const GlContext& ctx = renderer().context();
  std::printf("GL_RENDERER=%s GL_VERSION=%s backend=%s\n", ctx.renderer.c_str(), ctx.version.c_str(), ctx.backend().c_str());
  EXPECT_NE(ctx.renderer.find("llvmpipe"), std::string::npos);
  EXPECT_NE(ctx.version.find("Core Profile"), std::string::npos);
}

TEST(GlRender, EglAndOsmesaGiveTheSamePixels) {
  // The two software backends (gl_context.h) render into the renderer's own 4x MSAA FBOs: the
  // frames must be byte-identical, so the goldens hold whichever backend a machine has.
  std::unique_ptr<GlRenderer> osmesa, egl;
  try {
    osmesa = std::make_unique<GlRenderer>("osmesa");
    egl = std::make_unique<GlRenderer>("egl");
  } catch (const RenderError& e) {
    GTEST_SKIP() << "a backend is missing here: " << e.what();
  }
  EXPECT_EQ(egl->context().backend(), "egl");
  EXPECT_NE(egl->context().renderer.find("llvmpipe"), std::string::npos);
  const RunData run = read_run(case_dir("pendulum"));
  MeshLibrary meshes;
  const SceneBuilder scene(run, meshes, {});
  FrameStyle style;
  Image a, b;
  FrameRenderer(*osmesa, scene).render(20, {"side"}, 200, 150, style, a);
  FrameRenderer(*egl, scene).render(20, {"side"}, 200, 150, style, b);
  EXPECT_EQ(a.pixels, b.pixels);
  setenv("GIMBAL_GL", "glx", 1);
  EXPECT_THROW(requested_gl_backend(), InputError);
  unsetenv("GIMBAL_GL");
}

TEST(GlRender, RedBoxInFrontOfTheCameraColoursTheCentre) {
  const auto dir = write_run_dir("gl_red_box", tiny_model("red", {red_box()}, front_camera()), box_columns(),
                                 {{0, 0, 0, 0, 1, 0, 0, 0}});
  CaseRender opt;
  opt.style.overlay = false;
  const Image img = render_run(read_run(dir), 0, opt);
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  const uint8_t* c = img.at(80, 60);
  EXPECT_GT(c[0], 120);
  EXPECT_LT(c[1], 60);
  EXPECT_LT(c[2], 60);
  const uint8_t* corner = img.at(2, 2);   // sky, not red
  EXPECT_GT(corner[2], corner[0]);
}

TEST(GlRender, BodyMovedRightMovesRightAndUpMovesUp) {
  const auto dir = write_run_dir("gl_moves", tiny_model("moves", {red_box()}, front_camera()), box_columns(),
                                 {{0, 0, 0, 0, 1, 0, 0, 0}, {1.0 / 30, 0.6, 0, 0, 1, 0, 0, 0}, {2.0 / 30, 0, 0, 0.5, 1, 0, 0, 0}});
  const RunData run = read_run(dir);
  CaseRender opt;
  opt.style.overlay = false;
  const Eigen::Vector2d c0 = red_centroid(render_run(run, 0, opt));
  const Eigen::Vector2d c1 = red_centroid(render_run(run, 1, opt));
  const Eigen::Vector2d c2 = red_centroid(render_run(run, 2, opt));
  EXPECT_NEAR(c0.x(), 79.5, 1.5);
  EXPECT_GT(c1.x(), c0.x() + 15);      // +x is right in this camera
  EXPECT_NEAR(c1.y(), c0.y(), 1.5);
  EXPECT_LT(c2.y(), c0.y() - 15);      // +z is up: smaller row index (rows run top to bottom)
}

TEST(GlRender, MagnificationZeroDrawsTheUndeformedShape) {
  const RunData run = read_run(case_dir("flexible"));
  CaseRender zero;
  zero.scene.magnify = 0;
  zero.style.overlay = false;
  // Undeformed: the same beam with every modal coordinate zero, at any magnification.
  RunData undeformed = run;
  for (int r = 0; r < undeformed.trajectory.rows; ++r)
    for (const char* c : {"beam.q1", "beam.q2"})
      undeformed.trajectory.values[size_t(r) * undeformed.trajectory.cols() + undeformed.trajectory.find(c)] = 0;
  CaseRender any = zero;
  any.scene.magnify = 50;
  const Image a = render_run(run, 3, zero), b = render_run(undeformed, 3, any);
  EXPECT_EQ(a.pixels, b.pixels);
  CaseRender big = zero;
  big.scene.magnify = 20;
  EXPECT_NE(render_run(run, 3, big).pixels, a.pixels);   // and the deformation does show
}

TEST(GlRender, BoxPrimitiveEqualsTheSameBoxAsAMesh) {
  const auto dir = gimbal::test::scratch_dir("gl_box_mesh");
  std::ofstream obj(dir / "cube.obj");
  obj << "v -0.25 -0.25 -0.25\nv 0.25 -0.25 -0.25\nv 0.25 0.25 -0.25\nv -0.25 0.25 -0.25\n"
         "v -0.25 -0.25 0.25\nv 0.25 -0.25 0.25\nv 0.25 0.25 0.25\nv -0.25 0.25 0.25\n"
         "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  obj.close();
  json mesh_body = {{"name", "box"},
                    {"visual", {{{"shape", "mesh"}, {"file", (dir / "cube.obj").string()}, {"color", {0.9, 0.1, 0.1, 1.0}}}}}};
  const auto d1 = write_run_dir("gl_box_prim", tiny_model("m", {red_box()}, front_camera()), box_columns(), {{0, 0, 0, 0, 1, 0, 0, 0}});
  const auto d2 = write_run_dir("gl_box_as_mesh", tiny_model("m", {mesh_body}, front_camera()), box_columns(), {{0, 0, 0, 0, 1, 0, 0, 0}});
  CaseRender opt;
  opt.style.overlay = false;
  const Image a = render_run(read_run(d1), 0, opt), b = render_run(read_run(d2), 0, opt);
  DiffOptions tol;   // flat faces either way; the mesh has smooth normals off only where assimp merges
  tol.max_fraction = 0.02;
  tol.max_rms = 4;
  const DiffResult r = compare_images(a, b, tol);
  EXPECT_TRUE(r.pass) << r.summary();
}

TEST(GlRender, SameRunGivesByteIdenticalFrames) {
  CaseRender opt;
  const Image a = render_case("pendulum", 12, opt), b = render_case("pendulum", 12, opt);
  EXPECT_EQ(a.pixels, b.pixels);
  const auto dir = gimbal::test::scratch_dir("gl_png_bytes");
  write_png(dir / "a.png", a);
  write_png(dir / "b.png", b);
  std::ifstream fa(dir / "a.png", std::ios::binary), fb(dir / "b.png", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(sa, sb);
}

TEST(GlRender, ImageRowsRunTopToBottom) {
  // The ground is at the bottom of a side view, the sky at the top.
  CaseRender opt;
  opt.style.overlay = false;
  const Image img = render_case("panels", 0, opt);
  const uint8_t* top = img.at(5, 2);
  const uint8_t* bottom = img.at(5, img.height - 3);
  EXPECT_GT(top[2], top[0] + 20);                 // blue sky
  EXPECT_LT(std::abs(bottom[2] - bottom[0]), 12); // grey ground
}

TEST(GlRender, TransparentRenderIsPremultipliedCoverage) {
  CaseRender opt;
  opt.style.overlay = false;
  opt.style.transparent = true;
  const Image img = render_case("partial", 0, opt);
  ASSERT_EQ(img.channels, 4);
  int opaque = 0, clear = 0, bad = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    const uint8_t* p = &img.pixels[i];
    if (p[3] == 255) ++opaque;
    if (p[3] == 0) ++clear;
    if (p[0] > p[3] || p[1] > p[3] || p[2] > p[3]) ++bad;   // premultiplied: colour <= alpha
  }
  EXPECT_GT(opaque, 100);
  EXPECT_GT(clear, img.width * img.height / 2);
  EXPECT_EQ(bad, 0);
}

TEST(GlRender, StripTileEqualsTheFrameRenderedAlone) {
  const RunData run = read_run(case_dir("pendulum"));
  StripOptions so;
  so.times = {0.5};
  so.tile_width = 160;
  so.tile_height = 120;
  so.output = gimbal::test::scratch_dir("gl_strip_tile") / "strip.png";
  make_strip(run, so);
  const Image strip = read_png(so.output);
  CaseRender opt;
  opt.width = 160;
  opt.height = 120;
  opt.style.overlay = false;
  const Image alone = render_run(run, 15, opt);
  const int m = 6;   // the strip's margin at this tile size
  Image tile(160, 120, 3);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      for (int k = 0; k < 3; ++k) tile.at(x, y)[k] = strip.at(x + m, y + m)[k];
  EXPECT_EQ(tile.pixels, alone.pixels);
}

TEST(GlRender, RenderFramesWritesOnePngPerFrameForEachView) {
  const auto dir = gimbal::test::scratch_dir("gl_frames");
  std::filesystem::copy(case_dir("panels"), dir, std::filesystem::copy_options::recursive);
  RenderOptions o;
  o.views = {"side", "top+front"};
  o.width = 96;
  o.height = 64;
  o.from = 0.1;
  o.to = 0.3;
  o.quiet = true;
  const RenderReport r = render_frames(read_run(dir), o);
  EXPECT_EQ(r.frames, 7);   // t = 3/30 .. 9/30
  for (const char* v : {"side", "top+front"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / v / "000006.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "frames" / v / "000007.png"));
  }
  const Image f = read_png(dir / "frames" / "side" / "000000.png");
  EXPECT_EQ(f.width, 96);
  EXPECT_EQ(f.channels, 3);
}

TEST(GlRender, FramesInFlightEqualFramesRenderedOneAtATime) {
  // render_frames draws frame k+1 before reading frame k back (two read-back slots).
  const auto dir = gimbal::test::scratch_dir("gl_frames_in_flight");
  std::filesystem::copy(case_dir("panels"), dir, std::filesystem::copy_options::recursive);
  const RunData run = read_run(dir);
  RenderOptions o;
  o.views = {"top+front"};
  o.width = 120;
  o.height = 80;
  o.from = 0.1;
  o.to = 0.3;
  o.quiet = true;
  ASSERT_EQ(render_frames(run, o).frames, 7);
  CaseRender opt;
  opt.view = "top+front";
  opt.width = 120;
  opt.height = 80;
  opt.style.shadows = run.render.shadows != ShadowMode::kOff;   // a small scene: "auto" is on
  opt.style.ground = run.render.ground;
  opt.style.background = run.render.background;
  opt.style.wireframe = run.render.wireframe;
  for (int k = 0; k < 7; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", k);
    const Image written = read_png(dir / "frames" / "top+front" / name);
    EXPECT_EQ(written.pixels, render_run(run, 3 + k, opt).pixels) << "frame " << k;
  }
}

TEST(GlRender, LongSpringsGetMoreTurnsNotAThinnerCoil) {
  // A 10 m spring in a 10 m scene: the coil keeps a radius of 3 % of the scene and gets one turn
  // per ~2.2 coil radii (15 turns), where 8 fixed turns would stretch it into a zigzag.
  const CoilShape c = coil_shape(10, 10);
  EXPECT_NEAR(c.radius, 0.3, 1e-6);
  EXPECT_EQ(c.turns, 15);
  EXPECT_NEAR(c.wire, 0.036, 1e-6);
  const CoilShape short_one = coil_shape(0.24, 1);   // a short spring: radius 1/12 of its length
  EXPECT_NEAR(short_one.radius, 0.02, 1e-6);
  EXPECT_EQ(short_one.turns, 5);
  const CoilShape given = coil_shape(10, 10, 0.5, 12);   // forces[].visual wins
  EXPECT_EQ(given.radius, 0.5f);
  EXPECT_EQ(given.turns, 12);
}

TEST(GlRender, CoilRadiusAndTurnsFromTheForcesVisual) {
  // Two bodies 1 m apart on a spring, seen from the side; visual.turns changes the coil.
  json a = red_box(), b = red_box();
  a["name"] = "a";
  b["name"] = "b";
  json model = tiny_model("coil", {a, b}, front_camera());
  model["render"]["cameras"]["cam"]["position"] = {0, -3, 0};
  model["forces"] = {{{"name", "s"}, {"type", "spring-damper"}, {"body1", "a"}, {"point1", {0, 0, 0}},
                      {"body2", "b"}, {"point2", {0, 0, 0}}, {"visual", {{"radius", 0.12}, {"turns", 4}}}}};
  std::vector<std::string> cols = {"t"};
  for (const char* n : {"a", "b"})
    for (const auto& c : body_columns(n)) cols.push_back(c);
  const std::vector<std::vector<double>> rows = {{0, -0.7, 0, 0, 1, 0, 0, 0, 0.7, 0, 0, 1, 0, 0, 0}};
  CaseRender opt;
  opt.style.overlay = false;
  const Image four = render_run(read_run(write_run_dir("gl_coil4", model, cols, rows)), 0, opt);
  model["forces"][0]["visual"]["turns"] = 12;
  const Image twelve = render_run(read_run(write_run_dir("gl_coil12", model, cols, rows)), 0, opt);
  EXPECT_NE(four.pixels, twelve.pixels);
  // Along the coil's axis (image row 60), the wire crosses the row once per turn: count the dark
  // runs of the coil's grey between the boxes.
  auto crossings = [](const Image& img) {
    int runs = 0;
    bool in = false;
    for (int x = 62; x < 98; ++x) {
      const uint8_t* p = img.at(x, 60);
      const bool wire = std::abs(int(p[0]) - int(p[2])) < 20 && p[0] < 200;
      runs += wire && !in ? 1 : 0;
      in = wire;
    }
    return runs;
  };
  EXPECT_GT(crossings(twelve), crossings(four));
}

TEST(GlRender, GhostUsesOneCameraForEveryPose) {
  // The partial case follows the cart with its camera. A ghost of frames 0 and 7 through one
  // camera (frame 7's) shows the cart in two places; through each frame's own camera it would
  // show it in one.
  const RunData run = read_run(case_dir("partial"));
  StripOptions o;
  o.ghost = true;
  o.tile_width = 160;
  o.tile_height = 120;
  o.times = {run.time(0), run.time(7)};
  o.output = gimbal::test::scratch_dir("gl_ghost") / "ghost.png";
  const Image both = read_png(make_strip(run, o));
  o.times = {run.time(7)};
  o.output = gimbal::test::scratch_dir("gl_ghost_one") / "ghost.png";
  const Image last = read_png(make_strip(run, o));
  // Where the first pose is (the ghosts differ only by it) against where the last pose is (the
  // ghost of the last pose against its base, background and ground only).
  CaseRender base;
  base.width = 160;
  base.height = 120;
  base.style.overlay = false;
  base.style.bodies = false;
  base.style.camera_frame = 7;
  const Image bg = render_run(run, 7, base);
  auto centroid_x = [](const Image& p, const Image& q, int threshold) {
    double sum = 0;
    int n = 0;
    for (int y = 24; y < p.height; ++y)   // below the labels
      for (int x = 0; x < p.width; ++x) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p.at(x, y)[c]) - int(q.at(x, y)[c])));
        if (d > threshold) { sum += x; ++n; }
      }
    return n > 20 ? sum / n : -1e9;
  };
  const double first = centroid_x(both, last, 6), newest = centroid_x(last, bg, 20);
  EXPECT_LT(first, newest - 15) << "the first pose should be left of the last (the cart drives along +x)";
}

}  // namespace
}  // namespace gimbal::render::test
