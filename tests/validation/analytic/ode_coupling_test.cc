// Coupled extra ODE states ([P84] eqs. 24-25) and the stiff integrator option, against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

// A 1 kg body free along x, pushed by F = c with the controller state ċ = 1, c(0) = 0:
// c = t, ẍ = t, x = t³/6. The force reads the state and the state is integrated with the mechanics.
TEST(ExtraStates, StateDrivenForceGivesCubicMotion) {
  const Model m = load_scene_from_string(R"yaml(format: gimbal-scene/1
name: ramp-force
gravity: [0, 0, 0]
bodies:
  - {name: cart, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: rail, type: translational, body1: ground, body2: cart, at: [0, 0, 0], axis: [1, 0, 0]}
forces:
  - {name: push, type: force, body: cart, point: [0, 0, 0], frame: global, force: ["state(c)", 0, 0]}
states:
  - {name: c, initial: 0, rate: "1"}
simulation: {end_time: 2, frame_rate: 10, tolerance: 1.0e-10}
)yaml", "ramp.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  for (const auto& f : rec.frames) {
    EXPECT_NEAR(f.states[0], f.t, 1e-9) << f.t;
    EXPECT_NEAR(f.q[0], f.t * f.t * f.t / 6.0, 1e-8) << f.t;   // rtol 1e-10 on O(1) values
    EXPECT_NEAR(f.qd[0], f.t * f.t / 2.0, 1e-8) << f.t;
  }
}

// A critically damped stiff oscillator (k = 1e6 N/m, c = 2000 N s/m, m = 1 kg: ω = 1000 rad/s,
// ζ = 1) under gravity along −x, released from rest at x0 = 0.01 m:
// x(t) = x_eq + (x0 − x_eq)(1 + ω t) e^{−ω t}, x_eq = −m g / k.
// Both integrators must match it; BDF must need far fewer steps than Adams once it has settled.
SimulationResult run_oscillator(const std::string& integrator, FrameRecorder* rec) {
  const Model m = load_scene_from_string(R"yaml(format: gimbal-scene/1
name: stiff
gravity: [-9.81, 0, 0]
bodies:
  - {name: mass, mass: 1, inertia: [1, 1, 1], position: [0.01, 0, 0]}
joints:
  - {name: rail, type: translational, body1: ground, body2: mass, at: [0.01, 0, 0], axis: [1, 0, 0]}
forces:
  - {name: spring, type: spring-damper, body1: ground, point1: [-1, 0, 0], body2: mass, point2: [0, 0, 0],
     stiffness: 1.0e6, damping: 2000, free_length: 1.0}
simulation: {end_time: 5, frame_rate: 100, tolerance: 1.0e-8, abs_tolerance: 1.0e-11, integrator: )yaml" +
                                         integrator + "}\n",
                                         "stiff.yaml");
  return simulate(m, {}, rec);
}

TEST(StiffIntegrator, BdfMatchesCriticallyDampedSolutionWithFewSteps) {
  const double w = 1000, x0 = 0.01, x_eq = -9.81 / 1e6;
  FrameRecorder adams, bdf;
  const SimulationResult ra = run_oscillator("adams", &adams);
  const SimulationResult rb = run_oscillator("bdf", &bdf);
  ASSERT_TRUE(ra.ok) << ra.error;
  ASSERT_TRUE(rb.ok) << rb.error;
  for (const auto* rec : {&adams, &bdf})
    for (const auto& f : rec->frames) {
      const double x = x_eq + (x0 - x_eq) * (1 + w * f.t) * std::exp(-w * f.t);
      EXPECT_NEAR(f.q[0], x, 1e-8) << f.t;  // 1e-6 of the initial offset x0 = 0.01 m
    }
  // Adams is held to |h λ| within its small stability region for all 5 s; BDF is not.
  EXPECT_LT(rb.steps * 5, ra.steps) << "bdf " << rb.steps << " adams " << ra.steps;
}

}  // namespace
}  // namespace gimbal
