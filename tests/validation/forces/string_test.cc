// Tension-only spring-dampers (strings, docs/method.md §6.4) against closed forms: a slack
// string applies nothing, a hanging mass settles at the static stretch m g / k, and a mass thrown
// up from there falls freely while the string is slack, with the energy ½ k max(0, ℓ − ℓ₀)² + m g z
// + ½ m v² conserved across the slack and taut phases.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"
#include "solver/io/model_json.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

constexpr double kG = 9.81, kMass = 2.0, kStiffness = 1000.0, kFreeLength = 1.0;

// A bob on a vertical rail hanging from the ground point (0, 0, 0) by a string of free length 1 m.
std::string hanging(double z0, double vz0, double damping, double end_time) {
  char text[1024];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, -9.81]
bodies:
  - {name: bob, mass: 2.0, inertia: [0.1, 0.1, 0.1], position: [0, 0, %.17g], velocity: [0, 0, %.17g]}
joints:
  - {name: rail, type: translational, body1: ground, body2: bob, at: [0, 0, %.17g], axis: [0, 0, 1]}
forces:
  - {name: string, type: spring-damper, body1: ground, point1: [0, 0, 0], body2: bob, point2: [0, 0, 0],
     stiffness: 1000, damping: %.17g, free_length: 1.0, tension_only: true}
outputs:
  - {energy: true}
simulation: {end_time: %.17g, frame_rate: 200, tolerance: 1.0e-10}
)yaml", z0, vz0, z0, damping, end_time);
  return text;
}

TEST(Strings, SlackStringAppliesNothingTautOneIsASpring) {
  // slack (ℓ = 0.9 m < ℓ₀) and shortening or lengthening: g is gravity alone; taut (ℓ = 1.05 m) at
  // rest: k (ℓ − ℓ₀) = 50 N upwards
  for (double vz : {-3.0, 0.0, 3.0}) {
    const Model m = load_scene_from_string(hanging(-0.9, vz, 40.0, 1.0), "string.yaml");
    MultibodySystem sys(m);
    VecX q, qd, g;
    initial_coordinates(m, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.initialize_references();
    sys.evaluate_forces(&g);
    EXPECT_EQ(g[2], -kMass * kG) << "vz " << vz;
    EXPECT_EQ(g.segment<2>(0).norm(), 0.0);
  }
  const Model m = load_scene_from_string(hanging(-1.05, 0.0, 40.0, 1.0), "string.yaml");
  MultibodySystem sys(m);
  VecX q, qd, g;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, qd, VecX());
  sys.initialize_references();
  sys.evaluate_forces(&g);
  EXPECT_NEAR(g[2], -kMass * kG + kStiffness * 0.05, 1e-9);
  // and the renderer draws a string as a line
  EXPECT_EQ(model_to_json(m)["forces"][0]["draw"], "line");
}

TEST(Strings, DampedHangingMassSettlesAtStaticStretch) {
  // released at the free length (slack limit) from rest; c = 40 N s/m (ζ = 0.45): after 3 s the
  // stretch is m g / k = 19.62 mm to the decay e^{−ζωt} ≈ 1e-26
  const Model m = load_scene_from_string(hanging(-1.0, 0.0, 40.0, 3.0), "string.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(-rec.frames.back().q[2] - kFreeLength, kMass * kG / kStiffness, 1e-8);
}

TEST(Strings, ThrownMassFallsFreelyWhileSlack) {
  // from the static stretch x_s = m g / k, thrown up at 2 m/s: the oscillation amplitude v0/ω =
  // 89 mm exceeds x_s, so the string goes slack at speed sqrt(v0² − ω² x_s²) and the bob flies
  // freely; undamped, the energy is conserved throughout.
  const double x_s = kMass * kG / kStiffness, v0 = 2.0, omega = std::sqrt(kStiffness / kMass);
  const Model m = load_scene_from_string(hanging(-(kFreeLength + x_s), v0, 0.0, 1.0), "string.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const double e0 = rec.frames.front().outputs[2];
  int slack = 0;
  double highest = -10;
  for (const auto& f : rec.frames) {
    EXPECT_NEAR(f.outputs[2], e0, 1e-7) << f.t;  // kinetic + potential, J: measured 1.6e-8 of ~20 J
    const double l = -f.q[2];
    highest = std::max(highest, f.q[2]);
    if (l < kFreeLength - 1e-6) {
      ++slack;
      EXPECT_NEAR(f.qdd[2], -kG, 1e-7) << f.t;  // free fall: the string pulls nothing
    }
  }
  EXPECT_GT(slack, 5);
  // the flight's top: z = −ℓ₀ + (v0² − ω² x_s²)/(2 g)
  const double v_slack2 = v0 * v0 - omega * omega * x_s * x_s;
  EXPECT_NEAR(highest, -kFreeLength + v_slack2 / (2 * kG), 2e-4);  // frames every 5 ms near the top
}

}  // namespace
}  // namespace gimbal
