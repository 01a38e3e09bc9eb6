// Joint friction from the joint's reaction (docs/method.md §6.6) against closed forms:
// a block on an incline slides with a = g (sin θ − μ cos θ) above the friction angle and sticks
// below it, creeping at the regularization's bound v = v_s tan θ / μ; a flywheel on a revolute
// with pin friction spins down under the torque μ R_p m g in the time I ω₀ / (μ R_p m g).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

constexpr double kG = 9.81;

// A 3 kg block on a translational joint down an incline of angle θ, friction μ (static = kinetic),
// v_s = 1 mm/s, initial speed v0 down the slope.
Model incline(double theta_deg, double mu, double v0, double end_time, const char* integrator) {
  const double th = theta_deg * M_PI / 180;
  const double ux = std::cos(th), uz = -std::sin(th);
  char text[1400];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, -9.81]
bodies:
  - {name: block, mass: 3, inertia: [0.1, 0.1, 0.1], velocity: [%.17g, 0, %.17g]}
joints:
  - name: slide
    type: translational
    body1: ground
    body2: block
    at: [0, 0, 0]
    axis: [%.17g, 0, %.17g]
    friction: {mu: %.17g, stiction_velocity: 1.0e-3}
outputs:
  - {name: v, value: "vel(slide)"}
  - {name: f, value: "friction(slide)"}
simulation: {end_time: %.17g, frame_rate: 20, tolerance: 1.0e-9, integrator: %s}
)yaml", v0 * ux, v0 * uz, ux, uz, mu, end_time, integrator);
  return load_scene_from_string(text, "incline.yaml");
}

TEST(JointFriction, BlockSlidesWithTheClosedFormAcceleration) {
  // θ = 30°, μ = 0.3 < tan θ; from 1 m/s (far above v_s) the acceleration is constant:
  // s = v0 t + ½ a t², a = g (sin θ − μ cos θ) = 2.356 m/s²
  const double th = M_PI / 6, mu = 0.3, a = kG * (std::sin(th) - mu * std::cos(th));
  FrameRecorder rec;
  const SimulationResult r = simulate(incline(30, mu, 1.0, 2.0, "adams"), {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  for (const auto& f : rec.frames) {
    const double s = f.q[0] / std::cos(th);
    EXPECT_NEAR(s, f.t + 0.5 * a * f.t * f.t, 1e-6) << f.t;
    EXPECT_NEAR(f.outputs[0], 1.0 + a * f.t, 1e-6) << f.t;
    if (f.t > 0) {
      EXPECT_NEAR(f.outputs[1], -mu * 3 * kG * std::cos(th), 1e-6) << f.t;  // −μ N
    }
  }
}

TEST(JointFriction, BlockSticksBelowTheFrictionAngle) {
  // θ = 20°, μ = 0.5 > tan θ = 0.364: released at rest it sticks; the regularized law balances
  // the slope's pull at the creep speed v = v_s tan θ / μ = 0.728 mm/s (docs/method.md §8.5).
  const double th = 20 * M_PI / 180, mu = 0.5, v_s = 1e-3;
  FrameRecorder rec;
  const SimulationResult r = simulate(incline(20, mu, 0.0, 1.0, "bdf"), {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  for (const auto& f : rec.frames) EXPECT_LE(std::abs(f.outputs[0]), v_s) << f.t;  // never beyond the bound
  EXPECT_NEAR(rec.frames.back().outputs[0], v_s * std::tan(th) / mu, 1e-3 * v_s);
  EXPECT_LT(rec.frames.back().q[0] / std::cos(th), v_s * 1.0);  // crept less than v_s × 1 s
  // the same block at 30° (tan 30° = 0.577 > μ = 0.5) slips from rest: after 1 s its speed is
  // a·1 s less what the first ~1 ms of stiction cost (measured 6.9e-4 m/s)
  FrameRecorder slip;
  ASSERT_TRUE(simulate(incline(30, 0.5, 0.0, 1.0, "bdf"), {}, &slip).ok);
  const double a = kG * (std::sin(M_PI / 6) - 0.5 * std::cos(M_PI / 6));
  EXPECT_NEAR(slip.frames.back().outputs[0], a * 1.0, 2e-3);  // less the ~1 ms of stiction at the start
}

TEST(JointFriction, FlywheelSpinsDownInTheClosedFormTime) {
  // 10 kg flywheel, I = 0.5 kg m² about its horizontal axis, on a pin of radius 20 mm with μ = 0.2:
  // the pin carries m g radially, the friction torque is μ R_p m g = 0.3924 N m, so ω falls
  // linearly at 0.7848 rad/s² from 5 rad/s and stops at t = 6.371 s, then stays (|ω| ≤ v_s).
  const Model m = load_scene_from_string(R"yaml(gravity: [0, 0, -9.81]
bodies:
  - {name: wheel, mass: 10, inertia: [0.3, 0.5, 0.3], angular_velocity: [0, 5, 0]}
joints:
  - {name: axle, type: revolute, body1: ground, body2: wheel, at: [0, 0, 0], axis: [0, 1, 0]}
forces:
  - {name: pin, type: joint-friction, joint: axle, mu: 0.2, pin_radius: 0.02, stiction_velocity: 1.0e-3}
outputs:
  - {name: w, value: "rate(axle)"}
  - {name: load, value: "load(pin)"}
simulation: {end_time: 8, frame_rate: 20, tolerance: 1.0e-9, integrator: bdf}
)yaml", "flywheel.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const double decel = 0.2 * 0.02 * 10 * kG / 0.5, t_stop = 5.0 / decel;
  for (const auto& f : rec.frames) {
    if (f.t > 0) {
      EXPECT_NEAR(f.outputs[1], 0.02 * 10 * kG, 1e-6) << f.t;  // R_p ‖F_⊥‖ = R_p m g
    }
    if (f.t < t_stop - 0.01) {
      EXPECT_NEAR(f.outputs[0], 5.0 - decel * f.t, 1e-6) << f.t;  // measured 6.3e-8 rad/s
    }
    if (f.t > t_stop + 0.05) {
      EXPECT_LE(std::abs(f.outputs[0]), 1e-3) << f.t;
    }
  }
  // the stop time, extrapolated linearly from a frame 0.1 s before it
  const auto& before = rec.frames[static_cast<size_t>(std::floor(t_stop * 20)) - 2];
  EXPECT_NEAR(before.t + before.outputs[0] / decel, t_stop, 1e-6);  // measured 8e-8 s
}

}  // namespace
}  // namespace gimbal
