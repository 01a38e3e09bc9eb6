// Golden snapshot strips of the paper's applications: `gimbal simulate` of a short run of each
// scene, then `gimbal strip` at a small tile size, against tests/golden/data/<scene>_strip.png
// (the render goldens' tolerances). The strip checks the whole chain: the scene, the generated
// meshes under assets/, the solver and the renderer. A change in any of them that moves a pixel
// shows here. GIMBAL_UPDATE_GOLDEN=1 rewrites the baselines after a change that is meant.
#include "render/video.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
namespace fs = std::filesystem;

void expect_strip(const std::string& scene, const std::string& end_time, const std::string& times,
                  const std::string& view) {
  const fs::path dir = gimbal::test::scratch_dir("strip_" + scene);
  const std::string gimbal_bin = (gimbal::test::binary_dir() / "gimbal").string();
  const fs::path scene_file = gimbal::test::scenes_dir() / (scene + ".yaml");
  const ProcessResult sim = run_process(
      {gimbal_bin, "simulate", scene_file.string(), "-o", (dir / "run").string(), "--end-time", end_time, "-q"},
      "build the gimbal target");
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const ProcessResult strip = run_process({gimbal_bin, "strip", (dir / "run").string(), "--times", times, "--view", view,
                                           "--size", "192x108", "-o", (dir / "strip.png").string(), "-q"},
                                          "build the gimbal target");
  ASSERT_EQ(strip.exit_code, 0) << strip.output;
  expect_golden(scene + "_strip", read_png(dir / "strip.png"));
}

// The canopy inflated and spinning, from the side: its start, the line snatch and the steady descent.
TEST(PaperStrips, Parachute) { expect_strip("parachute", "3", "0,1.5,3", "side_chase"); }

// The left main gear before, on and after the bump (close-up camera).
TEST(PaperStrips, AircraftOverTheBump) { expect_strip("aircraft", "2.2", "1.95,2.05,2.2", "gear"); }

// The truck's chassis magnified 50 times (the deformation camera's own magnify, Fig. 12b): flat
// before the ramp, twisted as the right front wheel rises, at the top.
TEST(PaperStrips, TruckChassisTwistMagnified) { expect_strip("truck", "4", "1,2.5,4", "deformation"); }

}  // namespace
}  // namespace gimbal::render::test
