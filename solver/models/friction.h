#pragma once
// Friction laws as pure functions (docs/method.md §8.5): Coulomb friction with a smooth
// stiction regularization, a viscous part and an optional Stribeck curve, and the loads that make
// a joint's friction from its reaction (revolute pin, translational slider, cylindrical).
// v is the slip velocity of the law: m/s for sliding, rad/s for a pin (the caller's choice; the
// stiction and Stribeck velocities are in the same unit).
#include "common/math/types.h"

namespace gimbal::models {

enum class Regularization {
  kLinear,  // micro-slip [REAK], method.md §6.3: s = v/v_s for |v| ≤ v_s, sign(v) beyond (C0)
  kTanh,    // s = tanh(v/v_s) (C∞; reaches tanh 1 = 0.76 at v_s)
};

// The regularized sign s(v): odd, continuous, |s| ≤ 1 (the plain sign when v_stiction ≤ 0).
double regularized_sign(double v, double v_stiction, Regularization r);
// s(v)/v, finite at v = 0 (1/v_s there): what a law that splits one slip speed into components needs.
double regularized_sign_over_v(double v, double v_stiction, Regularization r);

struct FrictionLaw {
  double mu_static = 0;          // μ_s: the coefficient at the stiction velocity and below
  double mu_kinetic = 0;         // μ_k: the coefficient at speed (= μ_s: no drop)
  double stiction_velocity = 1e-3;  // v_s > 0, the regularization's velocity
  double transition_velocity = 0;   // v_t: μ_s → μ_k by the STEP cubic over [v_s, v_t];
                                    // 0: v_t = 2 v_s. Ignored with a Stribeck curve.
  double stribeck_velocity = 0;     // v_str > 0: μ = μ_k + (μ_s − μ_k) exp(−(|v|/v_str)^δ)
  double stribeck_exponent = 2;     // δ
  double viscous = 0;               // c_v ≥ 0: adds −c_v v
  Regularization regularization = Regularization::kLinear;
};

// μ(|v|) of the law.
double friction_coefficient(const FrictionLaw& law, double v);
// F = −μ(|v|) N s(v) − c_v v for a normal load N ≥ 0 (a force, or a torque when N is a torque
// load, e.g. μ-free pin load of revolute_friction_load). Continuous in v.
double friction_force(const FrictionLaw& law, double v, double normal_load);

// Geometry of joint friction after Adams' joint-friction inputs (docs/method.md §6.6).
struct JointFrictionGeometry {
  double pin_radius = 0;      // R_p: revolute/cylindrical pin radius (m)
  double friction_arm = 0;    // R_n: arm of the axial force of a revolute (m); 0: axial term off
  double bending_arm = 0;     // R_b: revolute/cylindrical bending reaction arm (m); 0: off
  double reaction_arm = 0;    // R_t: translational arm of the torsional couple (m); 0: off
  double overlap_length = 0;  // L_o: translational arm of the bending couple (m); 0: off
  double preload = 0;         // force (translational) or torque (revolute) added to the load
};

// Revolute: the torque load per unit μ from the reaction force F and couple T (any frame,
// h the unit joint axis in the same frame):
//   L = R_p ‖F − (F·h) h‖ + R_n |F·h| + R_p ‖T − (T·h) h‖ / R_b.
// The friction torque about h is friction_force(law, θ̇, L) − preload s(θ̇).
double revolute_friction_load(const JointFrictionGeometry& g, const Vec3& F, const Vec3& T, const Vec3& h);
// Translational: the force load per unit μ, u the unit slide axis:
//   L = ‖F − (F·u) u‖ + |T·u| / R_t + ‖T − (T·u) u‖ / L_o.
double translational_friction_load(const JointFrictionGeometry& g, const Vec3& F, const Vec3& T, const Vec3& u);

// Cylindrical: one slip speed for sliding and turning, v = sqrt(v_a² + (R_p ω)²), with the radial
// load N = ‖F_⊥‖ + ‖T_⊥‖/R_b; the friction μ(v) N s(v) acts against the slip direction:
//   F_a = −μ N (s(v)/v) v_a − c_v v_a,   τ = −μ N (s(v)/v) R_p² ω − c_v R_p² ω.
struct CylindricalFriction {
  double force = 0;   // along the axis
  double torque = 0;  // about the axis
};
CylindricalFriction cylindrical_friction(const FrictionLaw& law, const JointFrictionGeometry& g, double v_axial,
                                         double omega, const Vec3& F, const Vec3& T, const Vec3& h);

}  // namespace gimbal::models
