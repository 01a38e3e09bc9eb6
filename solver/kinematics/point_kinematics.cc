#include "solver/kinematics/point_kinematics.h"

#include "common/math/euler_params.h"

namespace gimbal {

FrameMotion body_motion(const BodyKin& b, const Vec3& r_dd, const Vec4& p_dd) {
  FrameMotion f;
  f.origin.r = b.r;
  f.origin.v = b.rd;
  f.origin.a = r_dd;
  f.A = b.A;
  const Mat34 E = E_matrix(b.p);
  f.omega = 2.0 * E * b.pd;   // ω = 2 E ṗ
  f.alpha = 2.0 * E * p_dd;   // α = 2 E p̈ (2 Ė ṗ = 0)
  return f;
}

PointMotion point_motion(const FrameMotion& body, const Vec3& s_local) {
  const Vec3 s = body.A * s_local;
  const Vec3 w_s = body.omega.cross(s);
  PointMotion p;
  p.r = body.origin.r + s;
  p.v = body.origin.v + w_s;
  p.a = body.origin.a + body.alpha.cross(s) + body.omega.cross(w_s);
  return p;
}

PointMotion seen_from(const PointMotion& P, const FrameMotion& B) {
  const Vec3 d = P.r - B.origin.r, d_dot = P.v - B.origin.v, d_ddot = P.a - B.origin.a;
  const Vec3& w = B.omega;
  const Vec3 v_rel = d_dot - w.cross(d);  // A_B ḋ'
  PointMotion out;
  out.r = B.A.transpose() * d;
  out.v = B.A.transpose() * v_rel;
  out.a = B.A.transpose() * (d_ddot - B.alpha.cross(d) - 2.0 * w.cross(v_rel) - w.cross(w.cross(d)));
  return out;
}

}  // namespace gimbal
