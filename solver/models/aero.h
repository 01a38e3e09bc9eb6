#pragma once
// Aerodynamic loads from coefficients (docs/method.md §8.6), at a body point, in the
// element's axes: x_a (chord, "forward"), z_a (the side lift is positive towards, "up"),
// y_a = z_a × x_a (to the left). Input is v_rel, the velocity of the air relative to the point
// (wind − velocity of the point), in those axes; the point moves through the air at u = −v_rel.
//   V = |v_rel|,  q = ½ ρ V²
//   α = atan2(−u_z, u_x)      angle of attack: > 0 when the air meets the lower (−z_a) face
//   β = asin(u_y / V)         sideslip: > 0 when the point moves towards +y_a
//   e_D = v_rel / V                         drag: along the relative air velocity
//   e_L = (y_a × e_D) / |y_a × e_D|         lift: ⟂ e_D, in the plane of e_D and z_a (the x_a–z_a
//                                           plane when β = 0); zero when the air runs along y_a
//   e_Y = e_D × e_L                         side force (= +y_a at α = β = 0)
//   F = q S (C_D e_D + C_L e_L + C_Y e_Y),   M = q S c (C_l, C_m, C_n) about (x_a, y_a, z_a).
// At α = β = 0, e_D = −x_a, e_L = z_a, e_Y = y_a.
#include "common/math/types.h"

namespace gimbal::models {

struct AeroFlow {
  double speed = 0;           // V (m/s)
  double alpha = 0;           // rad
  double beta = 0;            // rad
  double dynamic_pressure = 0;  // q (Pa)
  double mach = 0;            // V / a (0 when a is not given)
  Vec3 e_drag = Vec3::Zero(), e_lift = Vec3::Zero(), e_side = Vec3::Zero();  // element axes
};

struct AeroCoefficients {
  double drag = 0;                   // C_D
  double lift = 0;                   // C_L
  double side = 0;                   // C_Y
  Vec3 moment = Vec3::Zero();        // (C_l, C_m, C_n) about x_a, y_a, z_a
};

struct AeroLoad {
  Vec3 force = Vec3::Zero();   // element axes (N)
  Vec3 moment = Vec3::Zero();  // element axes, about the point (N·m)
};

// speed_of_sound ≤ 0: Mach is left 0.
AeroFlow aero_flow(const Vec3& v_rel, double density, double speed_of_sound);
// S the reference area (m²), c the reference length (m).
AeroLoad aero_load(const AeroFlow& flow, const AeroCoefficients& coefficients, double area, double length);

}  // namespace gimbal::models
