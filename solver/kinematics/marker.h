#pragma once
// The marker-kinematics layer between the bodies and what attaches to them (constraint kernels,
// force elements): a vector fixed on a body, a joint point s̄ or a joint axis ā, with its global
// value, rate, Jacobian over the body's coordinate block and the quadratic-velocity part of its
// second derivative. On a rigid body ā is constant; on a flexible body it moves with the modal
// coordinates, ā(a) = ā₀ + D a (docs/method.md §7.5), and the same kernels apply unchanged:
//   v = A ā,   ∂v/∂p = B(p, ā),   ∂v/∂a = A D,
//   v̇ = B(p, ā) ṗ + A D ȧ,
//   v̈ = B(p, ā) p̈ + A D ä + [B(ṗ, ā) ṗ + 2 B(p, D ȧ) ṗ]        (the bracket is `quadratic`).
#include "common/math/euler_params.h"
#include "common/math/types.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/model/attachment.h"

namespace gimbal {

// The most modal coordinates a flexible body may have (stack-sized Jacobian rows, no allocation).
constexpr int kMaxModes = 64;
using ModalRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxModes>;
using ModalJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxModes>;

// What a kernel evaluates: Φ alone (the Jacobian blocks are then not meaningful); Φ, its Jacobian
// and ν (which needs no velocities); all of them and γ; or Φ, ν and γ without the Jacobian (the
// acceleration solve, whose Φ_q was evaluated at the same positions).
enum class Terms { kResidual, kJacobian, kVelocity, kGamma };
inline bool wants_jacobian(Terms terms) { return terms == Terms::kJacobian || terms == Terms::kVelocity; }
inline bool wants_gamma(Terms terms) { return terms == Terms::kVelocity || terms == Terms::kGamma; }

// One body vector in use by a kernel. Only what `terms` wants is computed: B (and A D) with the
// Jacobian, v̇ and the quadratic term with γ; the kernels read no other member (Φ alone is
// evaluated at every Newton iteration).
struct RigidBodyVector {
  Vec3 a;        // global components
  Vec3 a_dot;    // time derivative
  Mat34 B;       // ∂a/∂p
  Vec3 Bdot_pd;  // the quadratic-velocity term: B(ṗ, ā) ṗ (+ 2 B(p, D ȧ) ṗ on a flexible body)
};
struct BodyVector : RigidBodyVector {
  ModalJacobian AD;  // ∂a/∂a_modal = A D (3 × num_modes; empty on a rigid body)
};

// The body vector ā (body components) of a rigid body: the kernels' fast path.
inline RigidBodyVector rigid_body_vector(const BodyKin& b, const Vec3& a_local, Terms terms) {
  RigidBodyVector v;
  v.a.noalias() = b.A * a_local;
  if (wants_jacobian(terms)) v.B = B_matrix(b.p, a_local);
  if (terms == Terms::kVelocity) {
    v.a_dot.noalias() = v.B * b.pd;
    v.Bdot_pd = B_quadratic(b.pd, a_local);
  } else if (terms == Terms::kGamma) {
    v.a_dot = B_times(b.p, a_local, b.pd);  // B ṗ without forming B
    v.Bdot_pd = B_quadratic(b.pd, a_local);
  }
  return v;
}

// The body vector ā₀ of body b, deformed by D when b is flexible (D null or empty: rigid).
inline BodyVector body_vector(const BodyKin& b, const Vec3& a_local, const Mat3X* D, Terms terms) {
  BodyVector v;
  if (b.num_modes == 0 || D == nullptr || D->cols() == 0) {
    static_cast<RigidBodyVector&>(v) = rigid_body_vector(b, a_local, terms);
    return v;
  }
  const int m = b.num_modes;
  const Eigen::Map<const VecX> a(b.a, m);
  const Vec3 abar = a_local + *D * a;  // ā(a) = ā₀ + D a
  v.a.noalias() = b.A * abar;
  if (wants_jacobian(terms)) {
    v.B = B_matrix(b.p, abar);
    v.AD.noalias() = b.A * *D;
  }
  if (wants_gamma(terms)) {
    const Eigen::Map<const VecX> ad(b.ad, m);
    const Vec3 abar_dot = *D * ad;  // d ā/dt in body components
    v.a_dot = B_times(b.p, abar, b.pd) + b.A * abar_dot;
    v.Bdot_pd = B_quadratic(b.pd, abar) + 2.0 * B_times(b.p, abar_dot, b.pd);  // B(ṗ,ā)ṗ + 2B(p,ā̇)ṗ
  }
  return v;
}

// A body vector or point ā (body components) in global axes and its rate, for measures and
// forces (not the kernels): A ā and ω × A ā on a rigid body (D null or empty), and through
// body_vector the deformed A(ā₀ + D a) with its time derivative on a flexible one (method.md §7.5).
// Without `with_rate`, a_dot is left zero.
struct VectorMotion {
  Vec3 a = Vec3::Zero(), a_dot = Vec3::Zero();
};
inline VectorMotion vector_motion(const BodyKin& b, const Vec3& a_local, const Mat3X* D, bool with_rate) {
  VectorMotion v;
  if (b.num_modes == 0 || D == nullptr || D->cols() == 0) {
    v.a.noalias() = b.A * a_local;
    if (with_rate) v.a_dot = b.omega().cross(v.a);
    return v;
  }
  const BodyVector w = body_vector(b, a_local, D, with_rate ? Terms::kGamma : Terms::kResidual);
  v.a = w.a;
  if (with_rate) v.a_dot = w.a_dot;
  return v;
}

// Adds c' ∂v/∂a to a kernel's modal Jacobian row (nothing on a rigid body).
inline void add_modal(ModalRow* row, const Eigen::Matrix<double, 1, 3>& c, const BodyVector& v) {
  if (v.AD.cols() == 0) return;
  if (row->cols() == 0) row->setZero(v.AD.cols());
  row->noalias() += c * v.AD;
}

}  // namespace gimbal
