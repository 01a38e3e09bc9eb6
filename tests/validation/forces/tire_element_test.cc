// Tire elements on roads (docs/method.md §6.7) against closed forms: a wheel dropped
// on flat ground settles at the static deflection m g / k; at chosen slips the forces are Fiala's
// (method.md's formulas, written out here); a locked wheel decelerates at μ g; a wheel meeting a
// step touches its corner ahead of the centre; a wheel rolling over a bump gives the same
// trajectory at every frame rate.
#include <cmath>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

constexpr double kG = 9.81;

TEST(Tire, WheelDroppedOnFlatGroundSettlesAtStaticDeflection) {
  // carrier (20 kg) on a vertical rail, wheel (5 kg, R = 0.3 m) on an axle: k = 2e5 N/m, c = 2236
  // N s/m (ζ = 0.5, ω = 89 rad/s), released touching the ground: after 1.5 s the transient is e^{−67}
  const Model m = load_scene_from_string(R"yaml(gravity: [0, 0, -9.81]
roads:
  - {name: ground_road}
bodies:
  - {name: carrier, mass: 20, inertia: [1, 1, 1], position: [0, 0, 0.3]}
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3]}
joints:
  - {name: rail, type: translational, body1: ground, body2: carrier, at: [0, 0, 0.3], axis: [0, 0, 1]}
  - {name: axle, type: revolute, body1: carrier, body2: wheel, at: [0, 0, 0.3], axis: [0, 1, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, road: ground_road,
     radial: {stiffness: 2.0e5, damping: 2236}, slip: {mu: [0.9, 0.7], cs: 5.0e4, calpha: 3.0e4}}
outputs:
  - {name: fz, value: "normal_force(tire)"}
  - {name: depth, value: "depth(tire)"}
simulation: {end_time: 1.5, frame_rate: 20, tolerance: 1.0e-10, integrator: bdf}
)yaml", "drop.yaml");
  EXPECT_TRUE(m.warnings.empty());
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const FrameData& f = rec.frames.back();
  const double delta = 25 * kG / 2.0e5;  // 1.226 mm
  EXPECT_NEAR(f.q[9], 0.3 - delta, 1e-9);  // the wheel's centre height, m
  EXPECT_NEAR(f.outputs[0], 25 * kG, 1e-5);
  EXPECT_NEAR(f.outputs[1], delta, 1e-9);
}

// A free wheel (R = 0.3 m) pressed δ = 10 mm into flat ground (k = 1e5: F_z = 1000 N) moving at
// V = 10 m/s, with its spin set for the slip κ and its path turned by the slip angle α.
struct Fiala {
  double fx, fy, mz;
};

// method.md §8.4, written out: S = min(1, sqrt(κ² + tan²α)), μ = μ_max − (μ_max − μ_min) S, ...
Fiala fiala_by_hand(double kappa, double alpha, double Fz) {
  const double mu_max = 0.9, mu_min = 0.7, Cs = 5e4, Ca = 3e4, w = 0.2;
  const double S = std::min(1.0, std::hypot(kappa, std::tan(alpha)));
  const double mu = mu_max - (mu_max - mu_min) * S;
  Fiala f{};
  const double kc = std::abs(mu * Fz / (2 * Cs)), ac = std::atan(3 * mu * Fz / Ca);
  f.fx = std::abs(kappa) < kc ? Cs * kappa
                              : (kappa > 0 ? 1 : -1) * (mu * Fz - mu * Fz * mu * Fz / (4 * std::abs(kappa) * Cs));
  const double sa = alpha > 0 ? 1 : alpha < 0 ? -1 : 0;
  if (std::abs(alpha) <= ac) {
    const double H = 1 - Ca * std::abs(std::tan(alpha)) / (3 * mu * Fz);
    f.fy = -mu * Fz * (1 - H * H * H) * sa;
    f.mz = mu * Fz * w * (1 - H) * H * H * H * sa;
  } else {
    f.fy = -mu * Fz * sa;
    f.mz = 0;
  }
  return f;
}

TEST(Tire, ForcesAtChosenSlipsAreFialas) {
  const double R = 0.3, delta = 0.01, V = 10, Re = R - delta, Fz = 1000, c_rr = 0.015;
  for (const auto& [kappa, alpha_deg] : std::vector<std::pair<double, double>>{
           {0.005, 0.0}, {0.02, 0.0}, {-0.3, 0.0}, {0.0, 2.0}, {0.0, -8.0}, {0.004, 1.5}, {-1.0, 0.0}}) {
    const double alpha = alpha_deg * M_PI / 180;
    // V_x = V, V_y = V tan α (α > 0: sliding towards +y_c = +y), Ω = (1 + κ) V / R_e
    const double Omega = (1 + kappa) * V / Re;
    char text[1200];
    std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, 0]
roads:
  - {name: flat}
bodies:
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, %.17g], velocity: [10, %.17g, 0],
     angular_velocity: [0, %.17g, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, width: 0.2, road: flat,
     radial: {stiffness: 1.0e5}, slip: {model: fiala, mu: [0.9, 0.7], cs: 5.0e4, calpha: 3.0e4},
     rolling_resistance: 0.015}
outputs:
  - {name: kappa, value: "kappa(tire)"}
  - {name: alpha, value: "slip_angle(tire)"}
)yaml", R - delta, V * std::tan(alpha), Omega);
    const Model m = load_scene_from_string(text, "slip.yaml");
    ASSERT_EQ(m.warnings.size(), 1u);  // the wheel has no axle: a warning, not an error
    MultibodySystem sys(m);
    VecX q, qd, g;
    initial_coordinates(m, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.evaluate_forces(&g);
    std::vector<double> out;
    sys.evaluate_outputs({}, &out);
    EXPECT_NEAR(out[0], kappa, 1e-12);
    EXPECT_NEAR(out[1], alpha, 1e-12);
    const Fiala f = fiala_by_hand(kappa, alpha, Fz);
    const std::string at = "kappa " + std::to_string(kappa) + " alpha " + std::to_string(alpha_deg);
    EXPECT_NEAR(g[0], f.fx, 1e-9) << at;  // contact frame = global axes here: x_c = x, y_c = y, n = z
    EXPECT_NEAR(g[1], f.fy, 1e-9) << at;
    EXPECT_NEAR(g[2], Fz, 1e-9) << at;
    // about the centre: s × F with s = −R_e z to the contact point, M_z about z, and the rolling
    // resistance −c_rr F_z R_e about the axis y (Ω > 0)
    const Vec3 F(f.fx, f.fy, Fz);
    const double s_roll = Omega > 0.1 ? 1.0 : Omega / 0.1;  // the micro-slip sign, rolling_velocity 0.1 rad/s
    const Vec3 n = Vec3(0, 0, -Re).cross(F) + Vec3(0, -c_rr * Fz * Re * s_roll, f.mz);
    const Vec3 n_from_g = 0.5 * E_matrix(q.segment<4>(3)) * g.segment<4>(3);
    EXPECT_NEAR((n_from_g - n).norm(), 0, 1e-9) << at;
  }
}

TEST(Tire, LockedWheelDeceleratesAtMuG) {
  // a 50 kg cart (its wheel locked: the tire is on the cart, which cannot turn) on a vertical rail
  // on a 10 g slider on a horizontal rail, from 10 m/s: κ = −1, S = 1, μ = μ_min = 0.7 and
  // F_x = −(μF_z − (μF_z)²/(4 C_s)) (method.md §8.4) with F_z = m g: a = 6.8664 m/s² ≈ μ g.
  const double m_cart = 50, m_slider = 0.01, k = 1e5, Cs = 1e6, mu = 0.7;
  const double Fz = m_cart * kG, delta = Fz / k;
  char text[1400];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, -9.81]
roads:
  - {name: runway}
bodies:
  - {name: slider, mass: 0.01, inertia: [0.001, 0.001, 0.001], position: [0, 0, %.17g], velocity: [10, 0, 0]}
  - {name: cart, mass: 50, inertia: [1, 1, 1], position: [0, 0, %.17g], velocity: [10, 0, 0]}
joints:
  - {name: track, type: translational, body1: ground, body2: slider, at: [0, 0, 0], axis: [1, 0, 0]}
  - {name: strut, type: translational, body1: slider, body2: cart, at: [0, 0, 0.3], axis: [0, 0, 1]}
forces:
  - {name: tire, type: tire, wheel: cart, axis: [0, 1, 0], radius: 0.3, road: runway,
     radial: {stiffness: 1.0e5, damping: 2000}, slip: {mu: [0.9, 0.7], cs: 1.0e6, calpha: 3.0e4}}
simulation: {end_time: 1.0, frame_rate: 20, tolerance: 1.0e-10}
)yaml", 0.3 - delta, 0.3 - delta);
  const Model m = load_scene_from_string(text, "braked.yaml");
  EXPECT_EQ(m.warnings.size(), 1u);
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const double a = (mu * Fz - mu * Fz * mu * Fz / (4 * Cs)) / (m_cart + m_slider);
  for (const auto& f : rec.frames) EXPECT_NEAR(f.qd[0], 10 - a * f.t, 1e-6) << f.t;
  EXPECT_NEAR(a, mu * kG, 1e-3 * mu * kG);
}

TEST(Tire, WheelMeetingAStepTouchesItsCornerAheadOfTheCentre) {
  // a 50 mm step at ξ = 1 m; the wheel (R = 0.3 m) hovers 0.1 mm above the ground before it, its
  // centre 0.299 m from the step's corner (1, 0.05): the disc touches the corner, 0.164 m ahead of
  // the centre, and the force points from the corner to the centre (backwards and up).
  const double R = 0.3, zc = R + 1e-4, xc = 1.0 - std::sqrt(0.299 * 0.299 - (zc - 0.05) * (zc - 0.05));
  char text[1200];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, 0]
roads:
  - name: street
    obstacles:
      - {type: step, at: 1.0, height: 0.05}
bodies:
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [%.17g, 0, %.17g]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, road: street, radial: {stiffness: 1.0e5}}
outputs:
  - {name: px, value: "contact_x(tire)"}
  - {name: pz, value: "contact_z(tire)"}
  - {name: depth, value: "depth(tire)"}
)yaml", xc, zc);
  const Model m = load_scene_from_string(text, "step.yaml");
  MultibodySystem sys(m);
  VecX q, qd, g;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, qd, VecX());
  sys.evaluate_forces(&g);
  std::vector<double> out;
  sys.evaluate_outputs({}, &out);
  EXPECT_NEAR(out[2], 1e-3, 1e-5);                 // δ = R − distance to the corner
  EXPECT_GT(out[0], xc + 0.15);                    // ahead of the centre ...
  EXPECT_NEAR(out[0], 1.0, 1e-3);                  // ... at the corner, to O(δ)
  EXPECT_NEAR(out[1], 0.05, 1e-3);
  const Vec3 to_centre = Vec3(xc - 1.0, 0, zc - 0.05).normalized();
  const Vec3 F = g.head<3>();
  EXPECT_NEAR(F.norm(), 1e5 * out[2], 1e-9);
  EXPECT_GT(F.normalized().dot(to_centre), std::cos(1.0 * M_PI / 180));  // within 1°
}

TEST(Tire, WheelRollingSlowlyOverABumpFollowsTheQuasiStaticEstimate) {
  // a free-spinning wheel (R = 0.3 m) and its carrier (25 kg in all) pulled at 25 mm/s over a
  // 1 − cos bump (H = 50 mm, D = 0.6 m); k = 1e6 N/m, so the static deflection is 0.25 mm. At this
  // speed the centre's vertical acceleration is small (z̈ ~ κ V² along its path), so quasi-statically the
  // centre rides on the offset of the bump at distance R − δ (δ ≈ mg/(k n_z)) and the normal force
  // balances the weight along the contact normal: F_z n_z = m g.
  const double R = 0.3, m = 25, k = 1e6, at = 0.35, D = 0.6, H = 0.05, delta = m * kG / k;
  char text[1600];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, -9.81]
roads:
  - name: lane
    obstacles:
      - {type: bump, at: 0.35, height: 0.05, diameter: 0.6}
bodies:
  - {name: slider, mass: 1, inertia: [0.1, 0.1, 0.1], position: [0, 0, %.17g]}
  - {name: carrier, mass: 20, inertia: [1, 1, 1], position: [0, 0, %.17g]}
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, %.17g]}
joints:
  - {name: track, type: translational, body1: ground, body2: slider, at: [0, 0, 0], axis: [1, 0, 0], drive: "0.025*t"}
  - {name: strut, type: translational, body1: slider, body2: carrier, at: [0, 0, 0.3], axis: [0, 0, 1]}
  - {name: axle, type: revolute, body1: carrier, body2: wheel, at: [0, 0, 0.3], axis: [0, 1, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, road: lane,
     radial: {stiffness: 1.0e6, damping: 1.0e4}}
outputs:
  - {name: fz, value: "normal_force(tire)"}
  - {name: cx, value: "contact_x(tire)"}
simulation: {end_time: 48, frame_rate: 2.5, tolerance: 1.0e-8, integrator: bdf}
)yaml", 0.0, R - delta, R - delta);
  const Model model = load_scene_from_string(text, "bump.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(model, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const auto bump = [&](double xi) {
    const double s = xi - at;
    return s < 0 || s > D ? 0.0 : 0.5 * H * (1 - std::cos(2 * M_PI * s / D));
  };
  const auto slope = [&](double xi) {
    const double s = xi - at;
    return s < 0 || s > D ? 0.0 : M_PI * H / D * std::sin(2 * M_PI * s / D);
  };
  int climbing = 0;
  for (const auto& f : rec.frames) {
    if (f.t < 1) continue;  // the start's small settling
    const double x = f.q[14], z = f.q[16];  // the wheel's centre
    const double n_z = 1 / std::hypot(1.0, slope(f.outputs[1]));
    // the offset curve at distance R − δ/n_z: max over the profile of h(ξ) + sqrt(ρ² − (ξ − x)²)
    const double rho = R - delta / n_z;
    double z_qs = 0;
    for (int i = -3000; i <= 3000; ++i) {
      const double xi = x + rho * i / 3000.0;
      z_qs = std::max(z_qs, bump(xi) + std::sqrt(std::max(0.0, rho * rho - (xi - x) * (xi - x))));
    }
    EXPECT_NEAR(z, z_qs, 2e-5) << f.t;  // m; measured ≤ 4.6e-6
    // N, 1 %: measured ≤ 0.72 % (1.77 N, 2026-12-17), at the bump's foot, where the disc touches
    // the ground and the flank at once and its resultant normal leans off the surface normal at
    // the resultant point; 0.1 m/s gave 2.2 %, so part of it is still dynamic
    EXPECT_NEAR(f.outputs[0] * n_z, m * kG, 0.01 * m * kG) << f.t;
    if (f.outputs[1] > x + 0.01) ++climbing;              // touching ahead of the centre: on the way up
  }
  EXPECT_GT(climbing, 10);
}

// The frame-rate reproducer (scenes/README.md, aircraft): a 0.178 m wheel on a sprung carrier
// driven at 15 m/s over a 5 cm bump, spinning at 84 rad/s, so its dependent Euler parameter passes
// 0 every 37 ms and the partition is renewed every few steps. Frames are evaluated from the
// integrator's dense output; a frame inside a step whose partition is ill conditioned once failed
// the branch check meant for the integrator's trial points and stopped the run (the aircraft at
// 1000 frames/s, at 2.095 s): it is now interpolated between the step's ends. Here the runs at 10,
// 120 and 1000 frames/s agree at the common times to the integrator's accuracy: at rtol 1e-8,
// coordinates within 2e-5 (measured 3.0e-6, the wheel's spin phase) and the normal force within
// 0.05 N of 255 N (measured 3.2e-5 N); at rtol 1e-6 the differences are 100 to 300 times larger
// (integrator error, not frames). This wheel passed before the fix too (a failing frame needs a
// step that is ill conditioned at a frame time, which depends on the whole system):
// paper_scenes_test's aircraft at 1000 frames/s is the run that stopped.
TEST(Tire, WheelOverABumpGivesTheSameTrajectoryAtEveryFrameRate) {
  const char* scene = R"yaml(gravity: [0, 0, -9.81]
parameters: {fps: 30, V: 15, R: 0.178}
roads:
  - name: lane
    obstacles:
      - {type: bump, at: 4.5, height: 0.05, diameter: 0.5}
bodies:
  - {name: slider, mass: 1, inertia: [0.1, 0.1, 0.1], position: [0, 0, 0]}
  - {name: carrier, mass: 20, inertia: [1, 1, 1], position: [0, 0, "R - 26*9.81/1.5e5"]}
  - {name: wheel, mass: 6, inertia: [0.05, 0.08, 0.05], position: [0, 0, "R - 26*9.81/1.5e5"],
     velocity: [V, 0, 0], angular_velocity: [0, "V/R", 0]}
joints:
  - {name: track, type: translational, body1: ground, body2: slider, at: [0, 0, 0], axis: [1, 0, 0], drive: "V*t"}
  - {name: strut, type: translational, body1: slider, body2: carrier, at: [0, 0, "R - 26*9.81/1.5e5"], axis: [0, 0, 1]}
  - {name: axle, type: revolute, body1: carrier, body2: wheel, at: [0, 0, "R - 26*9.81/1.5e5"], axis: [0, 1, 0]}
forces:
  - {name: susp, type: spring-damper, body1: slider, point1: [0, 0, 0.8], body2: carrier, point2: [0, 0, 0],
     stiffness: 4.0e4, damping: 2700}
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: R, road: lane,
     radial: {stiffness: 1.5e5, damping: 200}, slip: {mu: 0.8, cs: 1.5e4, calpha: 1.0e4}}
outputs:
  - {name: fz, value: "normal_force(tire)"}
simulation: {end_time: 1.0, frame_rate: fps, tolerance: 1.0e-8, integrator: bdf, max_step: 0.002}
)yaml";
  std::vector<FrameRecorder> runs;
  for (const double fps : {10.0, 120.0, 1000.0}) {
    const Model m = load_scene_from_string(scene, "frame_rates.yaml", {{"fps", fps}});
    FrameRecorder rec;
    const SimulationResult r = simulate(m, {}, &rec);
    ASSERT_TRUE(r.ok) << fps << " frames/s: " << r.error;
    runs.push_back(std::move(rec));
  }
  double worst_q = 0, worst_fz = 0, peak_fz = 0;
  int compared = 0;
  for (size_t k = 0; k < 2; ++k)   // each against the 1000 frames/s run, at the times they share
    for (const FrameData& a : runs[k].frames)
      for (const FrameData& b : runs[2].frames) {
        if (std::abs(b.t - a.t) > 1e-9) continue;
        worst_q = std::max(worst_q, (a.q - b.q).cwiseAbs().maxCoeff());
        worst_fz = std::max(worst_fz, std::abs(a.outputs[0] - b.outputs[0]));
        peak_fz = std::max(peak_fz, a.outputs[0]);
        ++compared;
      }
  EXPECT_EQ(compared, 11 + 41);   // every 0.1 s and every 0.025 s
  EXPECT_GT(peak_fz, 1.3 * 26 * kG);   // frames on the bump (0.3 … 0.333 s) are among them
  EXPECT_LT(worst_q, 2e-5);
  EXPECT_LT(worst_fz, 0.05);
  std::printf("frame rates: max |dq| %.3g, max |dFz| %.3g N, peak Fz %.1f N\n", worst_q, worst_fz, peak_fz);
}

// Slip relaxation (docs/method.md §6.7): a wheel steered by α₀ = 2° rolls at V = 10 m/s,
// its carrier held on a rail, from an undeformed tread (relaxed slip 0). The lateral slip relaxes
// as σ_y α̇ = V_y − |V_x| tan α, so α(t) = −α₀ (1 − e^{−t/τ}) with τ = σ_y/(V cos α₀) (tan α ≈ α:
// within 1e-3 α₀ at 2°, measured 4e-4), and F_y is Fiala's at that closed-form slip
// (fiala_by_hand above): within 0.3 % (or 0.05 N) at every frame (measured 0.19 N of 856 N). With σ = 1 mm (τ = 0.1 ms) the force after 5 ms is the unrelaxed tire's
// to 1e-6 relative: σ → 0 recovers the instantaneous slip.
std::string steered_wheel(const std::string& relaxation) {
  const double a0 = 2.0 * M_PI / 180, V = 10, R = 0.3, m = 205, k = 2e5, delta = m * kG / k;
  const double Vx = V * std::cos(a0), omega = Vx / (R - delta);
  char text[2000];
  std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, -9.81]
roads:
  - {name: flat}
bodies:
  - {name: slider, mass: 1, inertia: [0.1, 0.1, 0.1], position: [0, 0, 0], velocity: [%.17g, 0, 0]}
  - {name: carrier, mass: 200, inertia: [1, 1, 1], position: [0, 0, %.17g], velocity: [%.17g, 0, 0]}
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, %.17g], velocity: [%.17g, 0, 0],
     orientation: {axis: [0, 0, 1], angle: %.17g}, angular_velocity: [%.17g, %.17g, 0]}
joints:
  - {name: track, type: translational, body1: ground, body2: slider, at: [0, 0, 0], axis: [1, 0, 0], drive: "%.17g*t"}
  - {name: strut, type: translational, body1: slider, body2: carrier, at: [0, 0, %.17g], axis: [0, 0, 1]}
  - {name: axle, type: revolute, body1: carrier, body2: wheel, at: [0, 0, %.17g], axis: [%.17g, %.17g, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, width: 0.2, road: flat,
     radial: {stiffness: 2.0e5, damping: 2.0e4}, slip: {mu: [0.9, 0.7], cs: 5.0e4, calpha: 3.0e4%s}}
outputs:
  - {name: fy, value: "fy(tire)"}
  - {name: fz, value: "normal_force(tire)"}
  - {name: kappa, value: "kappa(tire)"}
simulation: {end_time: 0.2, frame_rate: 500, tolerance: 1.0e-10, integrator: bdf}
)yaml", V, R - delta, V, R - delta, V, a0, -std::sin(a0) * omega, std::cos(a0) * omega, V, R - delta, R - delta,
                -std::sin(a0), std::cos(a0), relaxation.c_str());
  return text;
}

TEST(Tire, LateralForceRelaxesWithTimeConstantSigmaOverV) {
  const double a0 = 2.0 * M_PI / 180, V = 10, sigma = 0.3, tau = sigma / (V * std::cos(a0));
  const Model m = load_scene_from_string(steered_wheel(", relaxation: [0, 0.3]"), "relax.yaml");
  ASSERT_EQ(m.forces.size(), 1u);
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(rec.frames.back().states.size(), 1);   // the relaxed slip angle, tire.alpha
  double worst = 0;
  for (const FrameData& f : rec.frames) {
    const double alpha = -a0 * (1 - std::exp(-f.t / tau));
    EXPECT_NEAR(f.states[0], alpha, 1e-3 * a0) << f.t;   // measured 4e-4 a0: tan α − α, neglected above
    const double fy = fiala_by_hand(0, alpha, f.outputs[1]).fy;
    EXPECT_NEAR(f.outputs[0], fy, 0.003 * std::abs(fy) + 0.05) << f.t;
    worst = std::max(worst, std::abs(f.outputs[0] - fy));
    EXPECT_NEAR(f.outputs[2], 0, 1e-6) << f.t;   // still rolling freely
  }
  EXPECT_GT(std::abs(rec.frames.back().outputs[0]), 500);   // a real side force (N)
  // at t = τ the force has risen to Fiala's force at 1 − 1/e of the slip
  std::printf("relaxation: worst |F_y - closed form| %.3g N, final F_y %.1f N\n", worst, rec.frames.back().outputs[0]);

  FrameRecorder at_once, short_sigma;
  ASSERT_TRUE(simulate(load_scene_from_string(steered_wheel(""), "none.yaml"), {}, &at_once).ok);
  ASSERT_TRUE(simulate(load_scene_from_string(steered_wheel(", relaxation: 0.001"), "short.yaml"), {}, &short_sigma).ok);
  ASSERT_EQ(at_once.frames.size(), short_sigma.frames.size());
  for (size_t k = 0; k < at_once.frames.size(); ++k) {
    if (at_once.frames[k].t < 0.005) continue;
    const double f0 = at_once.frames[k].outputs[0];
    EXPECT_NEAR(short_sigma.frames[k].outputs[0], f0, 1e-6 * std::abs(f0)) << at_once.frames[k].t;
  }
}

}  // namespace
}  // namespace gimbal
