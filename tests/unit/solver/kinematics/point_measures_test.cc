// Point measures px .. paz (docs/scene_format.md, "Point measures") against direct computation
// from the frame's q, q̇, q̈: r_P = r + A s̄', ṙ_P = ṙ + ω × s, r̈_P = r̈ + α × s + ω × (ω × s) in
// global axes (ω = 2 E ṗ, α = 2 E p̈), and the coordinates of P in another body's frame with their
// first and second time derivatives (checked by differentiating the frames numerically, 4th order).
#include <cmath>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

// A double pendulum swinging in 3-D (spherical joints), with a named point on each link.
const char* kScene = R"Y(gravity: [0, 0, -9.81]
bodies:
  - {name: arm, mass: 1, inertia: [0.1, 0.12, 0.02], position: [0.25, 0, 0], angular_velocity: [0, 1.0, 2.0],
     points: {elbow: [0.25, 0, 0]}}
  - {name: hand, mass: 0.5, inertia: [0.02, 0.03, 0.01], position: [0.75, 0, 0], angular_velocity: [1.5, 0, 0.5],
     points: {tip: [0.25, 0.05, -0.02]}}
joints:
  - {name: shoulder, type: spherical, body1: ground, body2: arm, at: [0, 0, 0]}
  - {name: wrist, type: spherical, body1: arm, body2: hand, at: [0.5, 0, 0]}
outputs:
  - {name: x, value: "px(hand, tip)"}
  - {name: y, value: "py(hand, tip)"}
  - {name: z, value: "pz(hand, tip)"}
  - {name: vx, value: "pvx(hand, tip)"}
  - {name: vy, value: "pvy(hand, tip)"}
  - {name: vz, value: "pvz(hand, tip)"}
  - {name: ax, value: "pax(hand, tip)"}
  - {name: ay, value: "pay(hand, tip)"}
  - {name: az, value: "paz(hand, tip)"}
  - {name: rx, value: "px(hand, tip, arm)"}
  - {name: ry, value: "py(hand, tip, arm)"}
  - {name: rz, value: "pz(hand, tip, arm)"}
  - {name: rvx, value: "pvx(hand, tip, arm)"}
  - {name: rvy, value: "pvy(hand, tip, arm)"}
  - {name: rvz, value: "pvz(hand, tip, arm)"}
  - {name: rax, value: "pax(hand, tip, arm)"}
  - {name: ray, value: "pay(hand, tip, arm)"}
  - {name: raz, value: "paz(hand, tip, arm)"}
simulation: {end_time: 1, frame_rate: 1000, tolerance: 1.0e-11}
)Y";

TEST(PointMeasures, GlobalAndRelativeAgainstDirectComputation) {
  const Model m = load_scene_from_string(kScene, "pendulum.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const Vec3 s_tip(0.25, 0.05, -0.02);
  for (size_t k = 2; k + 2 < rec.frames.size(); k += 97) {
    const FrameData& f = rec.frames[k];
    const Vec4 p = f.q.segment<4>(10), pd = f.qd.segment<4>(10), pdd = f.qdd.segment<4>(10);
    const Mat3 A = rotation_matrix(p);
    const Vec3 w = 2 * E_matrix(p) * pd, alpha = 2 * E_matrix(p) * pdd, s = A * s_tip;
    const Vec3 r_P = f.q.segment<3>(7) + s;
    const Vec3 v_P = f.qd.segment<3>(7) + w.cross(s);
    const Vec3 a_P = f.qdd.segment<3>(7) + alpha.cross(s) + w.cross(w.cross(s));
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(f.outputs[c], r_P[c], 1e-14) << f.t;
      EXPECT_NEAR(f.outputs[3 + c], v_P[c], 1e-13) << f.t;
      EXPECT_NEAR(f.outputs[6 + c], a_P[c], 1e-11) << f.t;
    }
    // in the arm's frame: d' = A_armᵀ (r_P − r_arm)
    const Mat3 A_arm = rotation_matrix(f.q.segment<4>(3));
    const Vec3 d_local = A_arm.transpose() * (r_P - Vec3(f.q.segment<3>(0)));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.outputs[9 + c], d_local[c], 1e-14) << f.t;
    // its rates: the fourth-order central difference of the neighbouring frames' d' (and of their
    // rates), h = 1 ms: truncation h⁴ f⁽⁵⁾/30 and the integration error (rtol 1e-11) over h, both
    // far below the tolerances
    const FrameData &fm2 = rec.frames[k - 2], &fm = rec.frames[k - 1], &fp = rec.frames[k + 1],
                    &fp2 = rec.frames[k + 2];
    const double h = fp.t - f.t;
    const auto rate = [&](int col) {
      return (-fp2.outputs[col] + 8 * fp.outputs[col] - 8 * fm.outputs[col] + fm2.outputs[col]) / (12 * h);
    };
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(f.outputs[12 + c], rate(9 + c), 1e-7) << f.t;
      EXPECT_NEAR(f.outputs[15 + c], rate(12 + c), 1e-5) << f.t;
    }
  }
}

TEST(PointMeasures, UnknownPointOrFrameIsLocated) {
  std::string text = kScene;
  text = text.substr(0, text.find("outputs:")) + "outputs:\n  - {name: x, value: \"px(hand, tipp)\"}\n"
                                                 "  - {name: y, value: \"px(hand, tip, elbow)\"}\n";
  std::string e;
  try {
    load_scene_from_string(text, "bad.yaml");
  } catch (const std::exception& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("body 'hand' has no point 'tipp' (did you mean 'tip'?)"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown frame body 'elbow'"), std::string::npos) << e;
}

}  // namespace
}  // namespace gimbal
