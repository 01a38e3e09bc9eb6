// Golden-image tests: small stored run directories (tests/golden/cases/) rendered and compared with
// baselines in tests/golden/data/ (per-channel tolerance 2, at most 0.1% of pixels differing, RMS
// at most 0.5). A failure writes actual/expected/diff images under build/golden_output/<name>/.
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {

TEST(Golden, PrimitivesAndMeshes) { expect_golden("primitives", render_case("primitives", 0)); }

TEST(Golden, PendulumSpringTrailJoints) { expect_golden("pendulum", render_case("pendulum", 20)); }

TEST(Golden, PanelsWithForceArrows) { expect_golden("panels", render_case("panels", 10)); }

TEST(Golden, FlexibleBeamMagnified) { expect_golden("flexible", render_case("flexible", 3)); }

// A struck free steel beam from the real solver (tests/golden/cases/flexible_solver: scene.yaml,
// make.sh) at t = 5 ms, bent in its first free-free mode (tip 1.75 mm down, middle 1.2 mm up),
// drawn at magnify 0 (undeformed), 1 (true: a quarter of a pixel, the same picture) and 50.
Image flexible_solver_frame(double magnify) {
  CaseRender opt;
  opt.scene.magnify = magnify;
  return render_case("flexible_solver", 5, opt);
}
TEST(Golden, FlexibleBeamFromSolverAtMagnify0) { expect_golden("flexible_solver_magnify0", flexible_solver_frame(0)); }
TEST(Golden, FlexibleBeamFromSolverAtMagnify1) { expect_golden("flexible_solver_magnify1", flexible_solver_frame(1)); }
TEST(Golden, FlexibleBeamFromSolverAtMagnify50) { expect_golden("flexible_solver_magnify50", flexible_solver_frame(50)); }

TEST(Golden, EquivalentBoxesFollowCamera) { expect_golden("partial", render_case("partial", 7)); }

// A road with a bump, a box pothole and a ramp under one wheel track, drawn from its samples.
TEST(Golden, RoadWithObstacles) { expect_golden("road", render_case("road", 0)); }

TEST(Golden, Wireframe) {
  CaseRender opt;
  opt.style.wireframe = true;
  opt.width = 160;
  opt.height = 120;
  expect_golden("wireframe", render_case("primitives", 0, opt));
}

}  // namespace
}  // namespace gimbal::render::test
