// IFToMM multibody benchmark A01, the simple pendulum (tests/validation/data/README.md):
// scenes/validation/iftomm_a01.yaml run for 2000 s and compared with the reference trajectory of the
// mass at every 0.5 s (4001 samples; frame_rate 2 puts a frame on each).
// Tolerance: the benchmark's high-precision class, max position error 1e-3 m over the run. The
// reference itself is printed with 6 digits (rounding 5e-7) and agrees with the closed form to 5e-7,
// and the mass's inertia of 1e-9 kg m² moves the phase by 3e-6 rad over the run, so what is measured
// is our integration error, at the scene's tolerance setting (rtol 1e-12, atol 1e-14; measured 2e-6 … 5e-6 m,
// against 9.5e-4 m at rtol 1e-10 with the default atol: the scene file lists the settings tried).
// The energy (a conservative system) and the link length (the revolute keeps |r| = 1) are checked at
// every frame as well.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/validation/support/reference_data.h"

namespace gimbal {
namespace {

TEST(IftommA01SimplePendulum, MatchesReferenceTrajectoryOver2000s) {
  const Model model = load_scene(validation::scene_path("iftomm_a01.yaml"));
  const validation::Table ref =
      validation::read_table(validation::data_path("iftomm/A01_simple_pendulum_reference_P1_xy.txt"));
  ASSERT_EQ(ref.size(), 4001u);
  FrameRecorder rec;
  const SimulationResult r = simulate(model, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(rec.frames.size(), 4001u);
  double max_err = 0, at = 0, max_dE = 0, max_len = 0;
  const double E0 = rec.frames[0].kinetic + rec.frames[0].potential;
  for (const auto& row : ref.rows) {
    const FrameData* f = validation::frame_at(rec.frames, row[0], model.simulation.frame_rate);
    ASSERT_NE(f, nullptr) << "t = " << row[0];
    const Vec3 p = validation::pos(*f, 0);
    const double err = std::hypot(p.x() - row[1], p.y() - row[2]);
    if (err > max_err) { max_err = err; at = row[0]; }
    max_dE = std::max(max_dE, std::abs(f->kinetic + f->potential - E0));
    max_len = std::max(max_len, std::abs(p.norm() - 1.0));
  }
  std::printf("A01: max position error %.3e m at t = %.1f s; max |E - E0| %.3e J; max | |r| - 1 | %.3e m; "
              "%ld steps, %ld repartitions, %.2f s wall\n", max_err, at, max_dE, max_len, r.steps, r.repartitions,
              r.wall_time_s);
  EXPECT_LT(max_err, 1e-3);  // IFToMM high-precision class (measured 2.2e-6 m)
  EXPECT_LT(max_dE, 1e-7);   // 1e-8 of the energy scale m g L = 9.81 J (measured 2.2e-8 J: see tests/validation/README.md)
  EXPECT_LT(max_len, 1e-9);
}

}  // namespace
}  // namespace gimbal
