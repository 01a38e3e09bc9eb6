#pragma once
// Position, velocity and acceleration of a body-fixed point, in global axes or as seen from
// another body's frame (the point measures px(body, point, frame), ..., docs/scene_format.md).
// With d = r_P − r_B the point's position from the frame body's CM:
//   position      d' = A_Bᵀ d
//   velocity      ḋ' = A_Bᵀ (ḋ − ω_B × d)                                   (seen from B)
//   acceleration  d̈' = A_Bᵀ (d̈ − α_B × d − 2 ω_B × (ḋ − ω_B × d) − ω_B × (ω_B × d))
// the coordinates of P in B's axes and their first and second time derivatives; B = ground gives
// the global r_P, ṙ_P, r̈_P. A rigid body's point: r_P = r + A s̄', ṙ_P = ṙ + ω × s,
// r̈_P = r̈ + α × s + ω × (ω × s), with ω = 2 E ṗ and α = 2 E p̈ ([P84] eq. 11; E(ṗ) ṗ = 0).
#include "common/math/types.h"
#include "solver/kinematics/body_kinematics.h"

namespace gimbal {

struct PointMotion {
  Vec3 r = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
};

// The motion of a frame: its origin's motion and its rotation A, ω, α (global).
struct FrameMotion {
  PointMotion origin;
  Mat3 A = Mat3::Identity();
  Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();
};

// Body b's CM and rotation from its kinematics and its accelerations r̈, p̈ (zero: the ground).
FrameMotion body_motion(const BodyKin& b, const Vec3& r_dd, const Vec4& p_dd);

// The body-fixed point s̄' (body components) of a body moving as `body`.
PointMotion point_motion(const FrameMotion& body, const Vec3& s_local);

// P as seen from frame B (the equations above).
PointMotion seen_from(const PointMotion& P, const FrameMotion& B);

}  // namespace gimbal
