// The benchmark's N-link spatial chain (bench/solver, issue 2): N boxes 0.1 x 0.1 x 1 m of 1 kg on
// spherical joints, straight along +x, turning at 0.1 rad/s about +z, falling under gravity. It
// whips as it swings down; the conservative system must keep its energy. Solver changes that made
// the Newton solve of the dependent coordinates land on another solution showed here as jumps of
// tens of joules (the 32-link chain gained 45 J at t = 2.61 s at rtol = atol = 1e-6; the 64-link
// one 176 J at 3.6 s), while every constraint still held. Under that change the 64-link case
// below fails with 8.9e-3.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "tests/support/model_builder.h"

namespace gimbal {
namespace {

Model chain(int n, double tol, double end_time) {
  Model m;
  m.gravity = Vec3(0, 0, -9.81);
  const Vec3 w(0, 0, 0.1);
  const Vec3 J((0.01 + 0.01) / 12.0, (1.0 + 0.01) / 12.0, (1.0 + 0.01) / 12.0);
  for (int k = 0; k < n; ++k) {
    const Vec3 r(k + 0.5, 0, 0);
    test::add_body(&m, "link" + std::to_string(k), 1.0, J, r, Vec4(1, 0, 0, 0), w.cross(r), w);
    test::add_joint(&m, "ball" + std::to_string(k), "spherical", k - 1, k, Vec3(k, 0, 0));
  }
  m.simulation.end_time = end_time;
  m.simulation.frame_rate = 30;
  m.simulation.tolerance = tol;
  m.simulation.abs_tolerance = tol;
  return m;
}

struct Case {
  int n;
  double tol, end_time, max_rel_dE;  // relative to the scale N² m g L / 2
};

class SphericalChain : public ::testing::TestWithParam<Case> {};

TEST_P(SphericalChain, KeepsItsEnergyThroughTheWhip) {
  const Case c = GetParam();
  FrameRecorder rec;
  const SimulationResult r = simulate(chain(c.n, c.tol, c.end_time), {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const double scale = c.n * 9.81 * c.n / 2.0;
  const double E0 = rec.frames[0].kinetic + rec.frames[0].potential;
  double max_dE = 0;
  for (const auto& f : rec.frames) {
    max_dE = std::max(max_dE, std::abs(f.kinetic + f.potential - E0));
    EXPECT_LT(f.constraint_error, 1e-10) << "t = " << f.t;
  }
  EXPECT_LT(max_dE / scale, c.max_rel_dE);
}

// Bounds ~10x the measured figures of the benchmark (bench/results.md): 1.3e-5 (N = 32, 5 s) and
// 2.2e-6 (N = 64, 5 s) at 1e-6; the jumps above were 9e-3.
INSTANTIATE_TEST_SUITE_P(BenchmarkSettings, SphericalChain,
                         ::testing::Values(Case{32, 1e-6, 3.0, 2e-4}, Case{64, 1e-6, 4.0, 5e-5}));

}  // namespace
}  // namespace gimbal
