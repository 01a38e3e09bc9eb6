// A force element whose load becomes non-finite stops the run (docs/method.md §9): the
// result names the element and the time, and every frame before it was delivered.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

TEST(ElementFailure, NonFiniteForceStopsTheRunNamingElementAndTime) {
  // the push sqrt(0.25 − t) is NaN after t = 0.25 s
  const Model m = load_scene_from_string(R"Y(gravity: [0, 0, 0]
bodies:
  - {name: cart, mass: 1, inertia: [1, 1, 1]}
forces:
  - {name: push, type: force, body: cart, force: ["sqrt(0.25 - t)", 0, 0]}
simulation: {end_time: 1, frame_rate: 100}
)Y", "nan.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("force element 'push' (nan.yaml:5:5) gave a non-finite load"), std::string::npos) << r.error;
  // failed_at is the time reached (the last accepted step, at most max_step = 1/frame_rate before
  // the NaN starts); the message gives the time of the evaluation that saw it
  EXPECT_GT(r.failed_at, 0.239);
  EXPECT_LE(r.failed_at, 0.25);
  const size_t at = r.error.rfind("at t = ");
  ASSERT_NE(at, std::string::npos);
  const double seen = std::stod(r.error.substr(at + 7));
  EXPECT_GT(seen, 0.25);
  EXPECT_LT(seen, 0.26);
  ASSERT_GE(rec.frames.size(), 25u);
  EXPECT_NEAR(rec.frames.back().t, 0.25, 0.011);
  for (const auto& f : rec.frames) EXPECT_TRUE(f.q.allFinite());
  // x(t) = ∫∫ sqrt(0.25 − t): the frames before the failure are the physics, not garbage
  // = (2/3) 0.25^1.5 t − (4/15)(0.25^2.5 − (0.25 − t)^2.5)
  const double t = 0.2;
  const double x = (2.0 / 3.0) * std::pow(0.25, 1.5) * t - (4.0 / 15.0) * (std::pow(0.25, 2.5) - std::pow(0.25 - t, 2.5));
  EXPECT_NEAR(rec.frames[20].t, t, 1e-12);
  EXPECT_NEAR(rec.frames[20].q[0], x, 1e-6);
}

}  // namespace
}  // namespace gimbal
