// The two interdisciplinary worked examples in scenes/: the DC motor's PI speed loop against an
// independent integration of the same ODEs, and the hydraulic boom's final position and
// pressure against the static balance.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/model_builder.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

using test::parameter;

// The motor, controller and flywheel as plain ODEs, y = [ω, i, z]:
//   J ω̇ = Kt i − b ω,   L i̇ = Kp (ω_ref − ω) + Ki z − R i − Kt ω,   ż = ω_ref − ω.
struct MotorOdes {
  double J, b, R, L, Kt, Kp, Ki, w_ref;
  void rate(const double y[3], double dy[3]) const {
    const double V = Kp * (w_ref - y[0]) + Ki * y[2];
    dy[0] = (Kt * y[1] - b * y[0]) / J;
    dy[1] = (V - R * y[1] - Kt * y[0]) / L;
    dy[2] = w_ref - y[0];
  }
  void rk4(double y[3], double h) const {
    double k1[3], k2[3], k3[3], k4[3], t[3];
    rate(y, k1);
    for (int i = 0; i < 3; ++i) t[i] = y[i] + 0.5 * h * k1[i];
    rate(t, k2);
    for (int i = 0; i < 3; ++i) t[i] = y[i] + 0.5 * h * k2[i];
    rate(t, k3);
    for (int i = 0; i < 3; ++i) t[i] = y[i] + h * k3[i];
    rate(t, k4);
    for (int i = 0; i < 3; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
};

TEST(WorkedExamples, DcMotorPiLoopMatchesAnIndependentIntegration) {
  const Model m = load_scene((test::scenes_dir() / "dc_motor_pi.yaml").string());
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const MotorOdes ode{parameter(m, "J"),  parameter(m, "b"),  parameter(m, "R"),  parameter(m, "L"),
                      parameter(m, "Kt"), parameter(m, "Kp"), parameter(m, "Ki"), parameter(m, "w_ref")};
  // RK4 with h = 1e-5 s (the fast pole is −200 1/s: h λ = 2e-3, error ~ (h λ)⁴ per step)
  double y[3] = {0, 0, 0}, t = 0;
  const double h = 1e-5;
  double worst_w = 0, worst_i = 0;
  ASSERT_EQ(rec.frames.size(), 201u);
  for (const FrameData& f : rec.frames) {
    while (t < f.t - 0.5 * h) {
      ode.rk4(y, h);
      t += h;
    }
    const double w = f.outputs[0];  // outputs: speed, voltage, current
    worst_w = std::max(worst_w, std::abs(w - y[0]));
    worst_i = std::max(worst_i, std::abs(f.states[0] - y[1]));
    EXPECT_NEAR(f.states[1], y[2], 1e-6) << f.t;   // the integral of the speed error (rad)
    EXPECT_NEAR(f.outputs[2], f.states[0], 0.0);   // the output column is the state
  }
  // the multibody solution (flywheel on a revolute, BDF at rtol 1e-9) against the plain ODEs:
  // measured: 9.6e-7 rad/s and 1.3e-6 A
  EXPECT_LT(worst_w, 1e-5);  // rad/s, of a 20 rad/s set point
  EXPECT_LT(worst_i, 1e-5);  // A
  // the loop did its job: within 0.5 % of the set point at 2 s after a peak of 27.5 rad/s at 0.4 s
  EXPECT_NEAR(rec.frames.back().outputs[0], 20.0, 0.1);
  double peak = 0;
  for (const FrameData& f : rec.frames) peak = std::max(peak, f.outputs[0]);
  EXPECT_GT(peak, 22.0);
}

TEST(WorkedExamples, HydraulicBoomSettlesAtTheStaticBalance) {
  const Model m = load_scene((test::scenes_dir() / "hydraulic_boom.yaml").string());
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const double mass = parameter(m, "m"), Lb = parameter(m, "Lb"), b = parameter(m, "b"), h = parameter(m, "h");
  const double A = parameter(m, "A"), p_s = parameter(m, "p_s"), g = 9.81;
  // At rest the flow has stopped, so p = p_s, and the moments about the pivot balance:
  // p_s A (b h cos θ / l) = m g (Lb/2) cos θ  →  l* = 2 p_s A b h / (m g Lb),
  // and the geometry l² = b² + h² + 2 b h sin θ gives θ*.
  const double l_star = 2 * p_s * A * b * h / (mass * g * Lb);
  const double theta_star = std::asin((l_star * l_star - b * b - h * h) / (2 * b * h));
  const FrameData& last = rec.frames.back();
  // outputs: boom_angle_deg, pressure_MPa, cylinder_length
  // at t = 15 s (measured: p/p_s − 1 = 4.6e-8, l − l* = −6.8e-7 m, θ − θ* = −1.2e-4°; the slowest
  // mode, the boom on the orifice and the cylinder's friction, decays at about 1.1 /s)
  EXPECT_NEAR(last.states[0] * 1e6 / p_s, 1.0, 1e-6);
  EXPECT_NEAR(last.outputs[2], l_star, 1e-5);
  EXPECT_NEAR(last.outputs[0], theta_star * 180 / M_PI, 1e-3);
  // it held the boom level until the valve opened at 0.2 s (p0 is the static pressure there)
  for (const FrameData& f : rec.frames) {
    if (f.t <= 0.2) {
      EXPECT_NEAR(f.outputs[0], 0.0, 1e-6) << f.t;
    }
  }
  // and it rose by more than 30 degrees
  EXPECT_GT(last.outputs[0], 30.0);
}

}  // namespace
}  // namespace gimbal
