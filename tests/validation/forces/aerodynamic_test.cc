// Aerodynamic elements (docs/method.md §6.5) against hand-computed forces and
// the terminal speed of a falling body in the 1976 standard atmosphere.
#include <cmath>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"
#include "solver/models/atmosphere.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

// A flat plate (chord along body x, lift side body z) yawed 30° about global z, moving through
// still air of density 1.2 kg/m³ at 20 m/s with angle of attack α: its velocity in body axes is
// V (cos α, 0, −sin α). C_D = 0.1 + 2 sin²α, C_L = 2π α... as expressions of alpha, C_m = −0.05.
// By hand, in body axes: e_D = (−cos α, 0, sin α), e_L = (sin α, 0, cos α),
// F = q S (C_D e_D + C_L e_L), M = q S c (0, C_m, 0), q = ½ ρ V².
TEST(Aerodynamics, PlateForcesAtChosenAnglesMatchHandComputation) {
  const double V = 20, rho = 1.2, S = 0.5, c = 0.4, yaw = M_PI / 6;
  for (double alpha_deg : {-20.0, 0.0, 10.0, 30.0, 75.0}) {
    const double a = alpha_deg * M_PI / 180;
    const Mat3 A = rotation_matrix(from_axis_angle(Vec3::UnitZ(), yaw));
    const Vec3 v = A * Vec3(V * std::cos(a), 0, -V * std::sin(a));
    char text[1024];
    std::snprintf(text, sizeof text, R"yaml(gravity: [0, 0, 0]
bodies:
  - {name: plate, mass: 1, inertia: [0.1, 0.1, 0.1], orientation: {axis: [0, 0, 1], angle: {deg: 30}},
     velocity: [%.17g, %.17g, %.17g], points: {cp: [0.1, 0, 0]}}
forces:
  - {name: wing, type: aerodynamic, body: plate, point: cp, area: 0.5, chord: 0.4, density: 1.2,
     coefficients: {drag: "0.1 + 2*sin(alpha)^2", lift: "2*pi*alpha*cos(beta)", pitch: -0.05}}
outputs:
  - {name: a, value: "alpha(wing)"}
  - {name: q, value: "dynamic_pressure(wing)"}
)yaml", v.x(), v.y(), v.z());
    const Model m = load_scene_from_string(text, "plate.yaml");
    MultibodySystem sys(m);
    VecX q, qd, g;
    initial_coordinates(m, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.evaluate_forces(&g);
    const double qbar = 0.5 * rho * V * V;
    const double CD = 0.1 + 2 * std::sin(a) * std::sin(a), CL = 2 * M_PI * a;
    const Vec3 F_body = qbar * S * (CD * Vec3(-std::cos(a), 0, std::sin(a)) + CL * Vec3(std::sin(a), 0, std::cos(a)));
    const Vec3 F = A * F_body;
    EXPECT_NEAR((g.head<3>() - F).norm(), 0, 1e-11 * F.norm()) << alpha_deg;
    // the moment about the CM: the pitching couple plus s × F, s the cp at (0.1, 0, 0) body
    const Vec3 n = A * (Vec3(0, qbar * S * c * -0.05, 0) + Vec3(0.1, 0, 0).cross(F_body));
    const Vec3 n_from_g = 0.5 * E_matrix(q.segment<4>(3)) * g.segment<4>(3);  // g_p = 2 Eᵀ n, E Eᵀ = I
    EXPECT_NEAR((n_from_g - n).norm(), 0, 1e-11 * std::max(1.0, n.norm())) << alpha_deg;
    // measures of the element
    EXPECT_NEAR(sys.measure_of(MeasureRef{MeasureKind::kElement, 0, 0, -1}), a, 1e-14);
    std::vector<double> out;
    sys.evaluate_outputs({}, &out);
    EXPECT_NEAR(out[0], a, 1e-14);
    EXPECT_NEAR(out[1], qbar, 1e-12);
  }
}

// A 1 kg sphere-like body (C_D S = 0.5 m²) dropped from rest at 1000 m altitude: its speed
// approaches v_t(z) = sqrt(2 m g / (ρ(z) C_D S)) with ρ of the 1976 atmosphere at its altitude
// (≈ 5.9 m/s; the time constant v_t/g = 0.6 s, so after 10 s the transient is e^{−33}; the
// quasi-steady lag from ρ changing as it falls is ~1e-4 of v_t).
TEST(Aerodynamics, FallingBodyReachesTerminalSpeedOfTheStandardAtmosphere) {
  const Model m = load_scene_from_string(R"yaml(gravity: [0, 0, -9.80665]
bodies:
  - {name: ball, mass: 1, inertia: [0.01, 0.01, 0.01]}
forces:
  - {name: drag, type: aerodynamic, body: ball, area: 0.5, atmosphere: usa1976, origin_altitude: 1000,
     coefficients: {drag: 1.0}}
outputs:
  - {name: rho, value: "density(drag)"}
  - {name: h, value: "altitude(drag)"}
simulation: {end_time: 10, frame_rate: 10, tolerance: 1.0e-9}
)yaml", "fall.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const FrameData& f = rec.frames.back();
  const double z = 1000 + f.q[2];
  const double rho = models::atmosphere_1976(z).density;
  EXPECT_NEAR(f.outputs[0], rho, 1e-12);
  EXPECT_NEAR(f.outputs[1], z, 1e-9);
  const double v_t = std::sqrt(2 * 1.0 * 9.80665 / (rho * 1.0 * 0.5));
  EXPECT_NEAR(-f.qd[2], v_t, 1e-3 * v_t);
  EXPECT_NEAR(f.qd.head<2>().norm(), 0, 1e-12);
  // and the descent is slow enough that the density changed: 1000 m → about 945 m
  EXPECT_LT(z, 950);
}

}  // namespace
}  // namespace gimbal
