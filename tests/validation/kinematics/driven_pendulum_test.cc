// Kinematic analysis: a fully driven system (0 degrees of freedom). scenes/validation/driven_pendulum.yaml
// drives a compound pendulum (uniform bar, m = 2 kg, L = 1 m, pinned at one end) about its pin at
// θ(t) = ω0 t + α t²/2 under gravity; every quantity has a closed form (rigid-body kinematics and
// the moment equation about the fixed pin):
//   r = d (cos θ, sin θ, 0), ṙ = d θ̇ (−sin θ, cos θ, 0), r̈ = d θ̈ (−sin θ, cos θ, 0) − d θ̇² (cos θ, sin θ, 0)
//   τ_z = J_O θ̈ + m g d cos θ  (the driving torque on the bar, about the pin; J_O = J_cm + m d²)
//   F = m r̈ + m g e_y          (the pin force on the bar)
// With no free coordinate the motion comes from the position, velocity and acceleration solves
// alone, so the tolerances are those of the Newton solve and the linear solves: 1e-9 on positions
// and velocities, 1e-8 on accelerations, forces and torques (|values| up to ~30). Measured: pos 5e-14,
// vel 1e-12, acc 2.5e-9, ω/ω̇ 5.1e-9, force 5.1e-9, torque 3.4e-9.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/validation/support/reference_data.h"

namespace gimbal {
namespace {

// (This test found the 0-DOF crash fixed in 7d01820: a partition with no independent coordinates
// compared equal to the unset one, so S was never built; it ran disabled until then.)
TEST(DrivenPendulum, MatchesClosedFormKinematicsAndDrivingTorque) {
  const Model model = load_scene(validation::scene_path("driven_pendulum.yaml"));
  const double m = 2.0, L = 1.0, w0 = 3.0, alpha = -0.5, g = 9.81, d = L / 2;
  const double J_O = m * L * L / 12 + m * d * d;
  FrameRecorder rec;
  const SimulationResult r = simulate(model, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.dof, 0);
  ASSERT_EQ(rec.frames.size(), 81u);
  double e_pos = 0, e_vel = 0, e_acc = 0, e_w = 0, e_force = 0, e_torque = 0;
  for (const FrameData& f : rec.frames) {
    const double t = f.t;
    const double th = w0 * t + 0.5 * alpha * t * t, thd = w0 + alpha * t, thdd = alpha;
    const Vec3 u(std::cos(th), std::sin(th), 0), n(-std::sin(th), std::cos(th), 0);
    const Vec3 r_ref = d * u, v_ref = d * thd * n, a_ref = d * thdd * n - d * thd * thd * u;
    const double tau_ref = J_O * thdd + m * g * d * std::cos(th);
    const Vec3 F_ref = m * a_ref + m * g * Vec3::UnitY();
    e_pos = std::max(e_pos, (validation::pos(f, 0) - r_ref).cwiseAbs().maxCoeff());
    e_vel = std::max(e_vel, (validation::vel(f, 0) - v_ref).cwiseAbs().maxCoeff());
    e_acc = std::max(e_acc, (validation::acc(f, 0) - a_ref).cwiseAbs().maxCoeff());
    e_w = std::max(e_w, (validation::omega(f, 0) - thd * Vec3::UnitZ()).cwiseAbs().maxCoeff());
    e_w = std::max(e_w, (validation::omega_dot(f, 0) - thdd * Vec3::UnitZ()).cwiseAbs().maxCoeff());
    e_force = std::max(e_force, (f.reactions[0].force - F_ref).cwiseAbs().maxCoeff());
    e_torque = std::max(e_torque, std::abs(f.reactions[0].torque.z() - tau_ref));
    e_torque = std::max(e_torque, f.reactions[0].torque.head<2>().cwiseAbs().maxCoeff());
    EXPECT_LT(f.constraint_error, 1e-10) << "t = " << t;
  }
  std::printf("max errors: pos %.2e vel %.2e acc %.2e omega/omega_dot %.2e force %.2e torque %.2e\n", e_pos,
              e_vel, e_acc, e_w, e_force, e_torque);
  EXPECT_LT(e_pos, 1e-9);
  EXPECT_LT(e_vel, 1e-9);
  EXPECT_LT(e_acc, 1e-8);
  EXPECT_LT(e_w, 1e-8);
  EXPECT_LT(e_force, 1e-8);
  EXPECT_LT(e_torque, 1e-8);
}

}  // namespace
}  // namespace gimbal
