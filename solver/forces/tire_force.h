#pragma once
// A tire on a road (docs/scene_format.md, "Tires"; docs/method.md §6.7): the wheel's
// disc meets the road where it really touches (models/disc_contact.h); at the contact point the
// radial force with the capped damping form along the road normal, Fiala's longitudinal and
// lateral forces and aligning moment, and rolling resistance about the spin axis (models/tire.h).
#include <memory>

#include "solver/forces/force_kinds.h"
#include "solver/models/road.h"
#include "solver/models/tire.h"

namespace gimbal {

struct TireParams : ForceParams {
  int wheel = kGround;
  Vec3 centre_local = Vec3::Zero();    // the disc's centre, wheel coordinates
  Vec3 axis_local = Vec3::UnitY();     // the spin axis a, unit, wheel coordinates
  double radius = 0;                   // R (m)
  int road = -1;                       // index in Model::roads
  std::shared_ptr<const models::Road> road_model;
  double stiffness = 0, damping = 0;   // radial k (N/m), c (N s/m)
  bool has_slip = false;               // Fiala slip forces (else radial force and rolling resistance only)
  models::FialaParameters fiala;
  double v_min = 0.1;                  // m/s: the slip's speed floor
  double sigma_x = 0, sigma_y = 0;     // relaxation lengths σ_x, σ_y (m); 0: the slip acts at once
  double rolling_resistance = 0;       // c_rr (dimensionless)
  double rolling_velocity = 0.1;       // rad/s: the rolling-resistance sign's regularization
};

const ForceKind& tire_kind();

}  // namespace gimbal
