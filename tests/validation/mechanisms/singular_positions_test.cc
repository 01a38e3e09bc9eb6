// The parallelogram four-bar (scenes/parallelogram.yaml) folds flat twice per crank turn, where the
// constraint Jacobian loses rank and the anti-parallelogram branch crosses the physical one. Over a
// range of tolerance settings and end times (which change every step sequence) the run must stay
// on the parallelogram branch — the coupler parallel to the ground — and keep its energy. These
// are the settings under which earlier versions flipped branch (rtol 1e-9 with atol 1e-9 gained
// 244 J at t = 4.57 s inside a singular-position bridge; rtol 1e-6 flipped at t = 2.6 s; rtol =
// atol = 1e-6 wrote a frame at t = 7.0 s, on a flat position, with 3.3 J of spurious kinetic
// energy from the partitioned velocity solve there).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

struct Case {
  double rtol, atol, end_time, max_dE;  // max |E − E0| in J (E0 = 20.45 J)
};

class SingularPositions : public ::testing::TestWithParam<Case> {};

TEST_P(SingularPositions, StaysOnTheParallelogramBranch) {
  const Case c = GetParam();
  std::ifstream f(test::scenes_dir() / "parallelogram.yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  char sim[160];
  std::snprintf(sim, sizeof sim, "simulation: {end_time: %g, frame_rate: 30, tolerance: %g, abs_tolerance: %g}",
                c.end_time, c.rtol, c.atol);
  // the scene's simulation block replaced (a find, not std::regex: GCC 12's -Wmaybe-uninitialized
  // fires inside <regex> in the sanitizer build, which treats warnings as errors)
  std::string text = ss.str();
  const size_t block = text.find("simulation: {");
  ASSERT_NE(block, std::string::npos);
  text.replace(block, text.find('}', block) + 1 - block, sim);
  const Model m = load_scene_from_string(text, "parallelogram.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(rec.frames.size(), static_cast<size_t>(std::lround(c.end_time * 30)) + 1);
  const double E0 = rec.frames[0].kinetic + rec.frames[0].potential;
  double max_dE = 0, max_tilt = 0;
  for (const auto& fr : rec.frames) {
    max_dE = std::max(max_dE, std::abs(fr.kinetic + fr.potential - E0));
    // coupler (body 1) x axis stays along global x on the parallelogram branch
    const Vec3 x = rotation_matrix(fr.q.segment<4>(7 + 3)) * Vec3::UnitX();
    max_tilt = std::max(max_tilt, std::abs(std::atan2(x.y(), x.x())));
    EXPECT_LT(fr.constraint_error, 1e-9);
  }
  std::printf("parallelogram rtol %.0e atol %.0e, %.0f s: max |E - E0| %.3e J, tilt %.1e rad, %ld bridge steps\n",
              c.rtol, c.atol, c.end_time, max_dE, max_tilt, r.bridges);
  EXPECT_LT(max_tilt, 1e-6) << "left the parallelogram branch";
  EXPECT_LT(max_dE, c.max_dE) << "energy";
  EXPECT_GT(r.bridges, 0) << "no singular position was bridged";
}

// Energy bounds: ~2–20x the measured figures (which depend on the step sequence near the flat positions).
// Measured at the end of 2026-12-15 with the full-coordinate bridge (J): 1.4e-3, 4.5e-3, 3.5e-3
// (rtol 1e-6); 1.3e-6, 9.6e-7, 1.6e-6, 8.4e-6 (rtol 1e-9; with the Heun bridge up to 7.6e-4);
// 6.4e-8 (rtol 1e-11).
INSTANTIATE_TEST_SUITE_P(
    Settings, SingularPositions,
    ::testing::Values(Case{1e-6, 1e-9, 4, 5e-3}, Case{1e-6, 1e-9, 10, 1e-2}, Case{1e-6, 1e-6, 10, 2e-2},
                      Case{1e-9, 1e-12, 4, 1e-5},
                      Case{1e-9, 1e-12, 10, 2e-5}, Case{1e-9, 1e-9, 4, 1e-5}, Case{1e-9, 1e-9, 10, 6e-5},
                      Case{1e-11, 1e-14, 10, 6e-7}));

}  // namespace
}  // namespace gimbal
