#pragma once
// Aerodynamic force and moment at a body point (docs/scene_format.md, "Aerodynamic elements";
// docs/method.md §6.5): from the air's velocity relative to the point (wind −
// the point's velocity) in the element's axes, coefficient expressions of α, β and Mach, and the
// density of the 1976 standard atmosphere at the point's altitude (models/aero.h, atmosphere.h).
#include "solver/forces/force_kinds.h"

namespace gimbal {

struct AerodynamicParams : ForceParams {
  int body = kGround;
  Vec3 point_local = Vec3::Zero();     // s̄'_P, body coordinates
  Mat3 A_element = Mat3::Identity();   // columns: x_a (chord), y_a, z_a (lift side), body coordinates
  double area = 0;                     // S (m²)
  double chord = 0;                    // c (m), the moments' reference length
  // C_D, C_L, C_Y, C_l, C_m, C_n: expressions of alpha, beta, mach, t, parameters, system measures
  Expr coefficient[6];
  Expr wind[3];                        // global (m/s)
  bool standard_atmosphere = true;     // ρ, a from usa1976 at the altitude, else the two below
  Expr density, speed_of_sound;        // kg/m³, m/s (0: Mach left 0)
  double origin_altitude = 0;          // altitude of the global origin above sea level (m)
  Vec3 up = Vec3::UnitZ();             // −gravity/|gravity| (global z without gravity)
};

const ForceKind& aerodynamic_kind();

}  // namespace gimbal
