// Framing: for every preset and every shipped scene, everything drawn (every vertex of every item
// of every frame, the trails, the reaction arrows) projects inside the frame less the presets'
// stated margin (kFramingMargin on each side), and fills at least half of the frame's width or
// height. The runs come from the solver (a few seconds of each scene).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include <glm/vec4.hpp>

#include "common/run_format.h"
#include "render/draw_list.h"
#include "render/view.h"
#include "solver/cli/simulate_command.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal::test {
namespace {
namespace fs = std::filesystem;
using render::Camera;

struct Extent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
};

// The NDC extent of everything drawn over all frames through a camera that does not move.
Extent drawn_extent(const render::SceneBuilder& scene, const Camera& cam, double aspect) {
  Extent e;
  render::FrameScene fs;
  for (int f = 0; f < scene.run().frames(); ++f) {
    scene.build(f, fs);
    for (const auto& it : fs.items) {
      // planes (a runway, a floor) are fixed geometry that frames do not have to hold whole
      // (docs/render.md: they do not count in the motion bounds)
      if (it.mesh == render::MeshLibrary::kPlane || !it.framed) continue;   // and roads
      const render::TriMesh& m = scene.meshes().mesh(it.mesh);
      for (const glm::vec3& v : m.positions) {
        const glm::vec4 w = it.model * glm::vec4(v, 1.0f);
        e.add(cam.project(Vec3(w.x, w.y, w.z), aspect));
      }
    }
    for (const auto& t : fs.trails)
      for (int k = 0; k < t.count; ++k) e.add(cam.project(Vec3((*t.points)[size_t(k)].x, (*t.points)[size_t(k)].y, (*t.points)[size_t(k)].z), aspect));
  }
  return e;
}

TEST(Framing, EveryPresetFramesEveryShippedSceneWithTheMargin) {
  std::vector<fs::path> scenes;
  for (const fs::path& dir : {scenes_dir(), scenes_dir() / "validation"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  const double inside = 1 - 2 * render::kFramingMargin + 1e-6;   // float vertices: a micro-pixel
  for (const fs::path& scene : scenes) {
    const Model model = load_scene(scene.string());
    SimulateArgs args;
    args.scene = scene.string();
    args.out_dir = scratch_dir("framing_" + scene.stem().string()).string();
    args.end_time = std::min(model.simulation.end_time, 60.0 / model.simulation.frame_rate);   // 61 frames at most
    args.quiet = true;
    ASSERT_EQ(run_simulate(args), 0) << scene;
    const render::RunData run = render::read_run(args.out_dir);
    render::MeshLibrary meshes;
    render::SceneOptions opt;
    opt.show_forces = true;   // reaction arrows where the scene has reactions
    opt.show_joints = true;
    const render::SceneBuilder builder(run, meshes, opt);
    for (const std::string& preset : run_format::view_presets())
      for (const double aspect : {16.0 / 9, double(run.render.width) / run.render.height, 0.6}) {
        SCOPED_TRACE(scene.stem().string() + " " + preset + " aspect " + std::to_string(aspect));
        const Camera cam = render::resolve_camera(run_format::kPresetPrefix + preset, builder, 0, aspect);
        const Extent e = drawn_extent(builder, cam, aspect);
        EXPECT_GE(e.x0, -inside);
        EXPECT_LE(e.x1, inside);
        EXPECT_GE(e.y0, -inside);
        EXPECT_LE(e.y1, inside);
        EXPECT_GE(std::max(e.x1 - e.x0, e.y1 - e.y0) / 2, 0.5) << "fills " << (e.x1 - e.x0) / 2 << " of the width, "
                                                               << (e.y1 - e.y0) / 2 << " of the height";
      }
  }
}

}  // namespace
}  // namespace gimbal::test
