#pragma once
// Euler-parameter kinematics, [P84] eqs. (2)-(12) in the convention of docs/method.md §1:
//   A = E Gᵀ,  ω = 2 E ṗ (global),  ω' = 2 G ṗ (body),  B(p, a') = ∂(A(p) a')/∂p.
#include "solver/math/types.h"

namespace gimbal {

// ã: the skew matrix with ã b = a × b ([P84] under eq. 9).
Mat3 tilde(const Vec3& a);

// A(p) in the homogeneous form (e0² − eᵀe) I + 2 e eᵀ + 2 e0 ẽ: equals eq. (2) for |p| = 1 and has
// B(p, a') as its exact derivative for every p.
Mat3 rotation_matrix(const Vec4& p);

Mat34 E_matrix(const Vec4& p);  // [−e, ẽ + e0 I]
Mat34 G_matrix(const Vec4& p);  // [−e, −ẽ + e0 I], [P84] eq. (12)

// B(p, a') = 2 [ (e0 I + ẽ) a' ,  e a'ᵀ − (e0 I + ẽ) ã' ]   (3x4, linear in p)
Mat34 B_matrix(const Vec4& p, const Vec3& a_local);

// Unit quaternion of a rotation by `angle` about unit `axis` ([P84] eqs. 4-5).
Vec4 from_axis_angle(const Vec3& axis, double angle);
// Euler parameters of a rotation matrix (Shepperd's method), e0 >= 0.
Vec4 from_rotation_matrix(const Mat3& A);

// A right-handed orthonormal frame [f g h] whose third column is the unit vector h.
Mat3 frame_from_axis(const Vec3& h);

}  // namespace gimbal
