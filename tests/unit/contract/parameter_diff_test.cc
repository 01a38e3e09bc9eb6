// Two runs of one scene that differ by one parameter (a spring's stiffness): through a fixed
// camera, the pixels that differ lie where the mechanism is in one run or the other, never on the
// ground or the sky. The ground is placed from the scene's fixed geometry and gravity, not from the
// motion (render/ground.h), so a changed parameter does not repaint the floor.
#include <gtest/gtest.h>

#include "render/diff.h"
#include "solver/cli/simulate_command.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::test {
namespace {
namespace fs = std::filesystem;
using render::Image;

const char* kScene = R"Y(format: gimbal-scene/1
name: sprung-pendulum
parameters: {k: 1}
gravity: [0, 0, -9.81]
ground:
  visual: [{box: {size: [0.2, 0.2, 1.0]}, position: [0, 0.3, 0.5], color: [0.5, 0.5, 0.5]}]
bodies:
  - name: rod
    mass: 1
    inertia: [0.01, 0.1, 0.1]
    position: [0.5, 0, 1]
    visual: [{box: {size: [1.0, 0.08, 0.08]}, color: [0.2, 0.4, 0.8]}]
joints:
  - {name: pivot, type: revolute, body1: ground, body2: rod, at: [0, 0, 1], axis: [0, 1, 0]}
forces:
  - {name: spring, type: torsional-spring-damper, joint: pivot, stiffness: k}
simulation: {end_time: 0.5, frame_rate: 30}
render:
  size: [240, 160]
  views: [cam]
  cameras: {cam: {position: [0.3, -3.2, 0.9], target: [0.3, 0, 0.5], up: [0, 0, 1], fov: 45}}
  shadows: false
)Y";

fs::path simulate(const fs::path& dir, const std::string& k) {
  std::ofstream(dir / "scene.yaml") << kScene;
  SimulateArgs args;
  args.scene = (dir / "scene.yaml").string();
  args.out_dir = (dir / ("run-k" + k)).string();
  args.sets = {"k=" + k};
  args.quiet = true;
  EXPECT_EQ(run_simulate(args), 0);
  return args.out_dir;
}

TEST(ParameterDiff, DifferingPixelsLieWhereTheMechanismDiffers) {
  const fs::path dir = scratch_dir("parameter_diff");
  const render::RunData soft = render::read_run(simulate(dir, "1")), stiff = render::read_run(simulate(dir, "400"));
  const int frame = 12;   // t = 0.4 s: the stiff spring holds the rod up, the soft one lets it fall
  render::test::CaseRender opt;
  opt.style.overlay = false;
  opt.style.shadows = false;
  const Image a = render::test::render_run(soft, frame, opt), b = render::test::render_run(stiff, frame, opt);
  // Where the mechanism is in either run: its coverage in a transparent render, widened by 2 px.
  render::test::CaseRender cover = opt;
  cover.style.transparent = true;
  const Image ma = render::test::render_run(soft, frame, cover), mb = render::test::render_run(stiff, frame, cover);
  auto covered = [&](int x, int y) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int u = std::clamp(x + dx, 0, a.width - 1), v = std::clamp(y + dy, 0, a.height - 1);
        if (ma.at(u, v)[3] > 0 || mb.at(u, v)[3] > 0) return true;
      }
    return false;
  };
  int differing = 0, outside = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
      if (d <= 2) continue;
      ++differing;
      if (!covered(x, y)) ++outside;
    }
  EXPECT_GT(differing, 200);   // the rods are in different places
  EXPECT_EQ(outside, 0) << outside << " differing pixels on the ground or the sky";
}

}  // namespace
}  // namespace gimbal::test
