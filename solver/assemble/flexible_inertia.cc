#include "solver/assemble/flexible_inertia.h"

#include <cmath>

#include "common/math/euler_params.h"

namespace gimbal {

FlexibleInertia::FlexibleInertia(const flex::ModalBody& body, const BodyBlock& block, bool stiffening)
    : body_(body), block_(block), terms_(flex::make_ffrf_terms(body.inertia)),
      stiffening_(stiffening && !body.geometric.empty()) {
  const int m = body.num_modes();
  loads_local_ = VecX::Zero(6 * static_cast<Eigen::Index>(body.geometric.attachment_nodes.size()));
  K_geo_ = MatX::Zero(m, m);
  a_ = VecX::Zero(m);
  ad_ = VecX::Zero(m);
  Qa_ = VecX::Zero(m);
  a_cached_ = VecX::Zero(m);
  ad_cached_ = VecX::Zero(m);
  M6_ = MatX::Zero(6 + m, 6 + m);
  Mq_ = MatX::Zero(7 + m, 7 + m);
  AD_ = flex::Mat3X::Zero(3, m);
  GD_ = MatX::Zero(4, m);
  w_ = VecX::Zero(6 + m);
  Mw_ = VecX::Zero(6 + m);
}

void FlexibleInertia::evaluate(const BodyKin& k) {
  const int m = body_.num_modes();
  for (int i = 0; i < m; ++i) {
    a_[i] = k.a[i];
    ad_[i] = k.ad ? k.ad[i] : 0.0;
  }
  const Vec3 v_local = k.A.transpose() * k.rd;  // v' = Aᵀṙ
  const Vec3 w_local = 2.0 * G_matrix(k.p) * k.pd;  // ω' = 2Gṗ
  // The terms are a function of (a, ȧ, v', ω') alone: the forces and the mass matrix of one
  // state evaluation (and the energies of an output frame) share one evaluation.
  if (cached_ && a_ == a_cached_ && ad_ == ad_cached_ && v_local == v_cached_ && w_local == w_cached_) return;
  flex::evaluate_ffrf(body_.inertia, a_, ad_, v_local, w_local, &terms_);
  a_cached_ = a_;
  ad_cached_ = ad_;
  v_cached_ = v_local;
  w_cached_ = w_local;
  cached_ = true;
}

void FlexibleInertia::add_forces(const BodyKin& k, const Vec3& gravity, VecX* g) {
  evaluate(k);
  const int m = body_.num_modes();
  Vec3 Qv = terms_.Qv_v, Qw = terms_.Qv_w;
  Qa_ = terms_.Qv_a;
  flex::add_gravity(body_.inertia, terms_, k.A.transpose() * gravity, &Qv, &Qw, &Qa_);
  // modal stiffness and damping: −ω_i² a_i − 2 ζ_i ω_i ȧ_i
  for (int i = 0; i < m; ++i) {
    const double w = std::sqrt(body_.omega2[i]);
    Qa_[i] -= body_.omega2[i] * a_[i] + 2.0 * body_.damping_ratio[i] * w * ad_[i];
  }
  if (stiffening_) {  // − K_geo(α, ε, ω') a
    flex::evaluate_geometric_stiffness(body_.geometric, alpha_local_, eps_local_, 2.0 * G_matrix(k.p) * k.pd,
                                       loads_local_, &K_geo_);
    Qa_.noalias() -= K_geo_ * a_;
  }
  // g_q = Lᵀ Q: r rows × A, p rows × 2Gᵀ
  g->segment<3>(block_.r()) += k.A * Qv;
  g->segment<4>(block_.p()) += 2.0 * G_matrix(k.p).transpose() * Qw;
  g->segment(block_.modal(), m) += Qa_;
}

void FlexibleInertia::write_mass(const BodyKin& k, const int* slots, double* kv) {
  evaluate(k);
  const int m = body_.num_modes(), n = 7 + m;
  // M_q = Lᵀ 𝕄 L by blocks, L = blockdiag(Aᵀ, 2G, I):
  //   [ m A Aᵀ     −A S̃ 2G         A Ct   ]
  //   [ ·       (2G)ᵀ J 2G      (2G)ᵀ D   ]      (symmetric; A Aᵀ = I on |p| = 1)
  //   [ ·           ·             Maa     ]
  const flex::InertiaInvariants& inv = body_.inertia;
  const Mat34 G2 = 2.0 * G_matrix(k.p);
  const Mat34 rp = -k.A * (tilde(terms_.S) * G2);
  Mq_.setZero();
  Mq_.topLeftCorner<3, 3>().noalias() = inv.mass * (k.A * k.A.transpose());
  Mq_.block<3, 4>(0, 3) = rp;
  Mq_.block<4, 3>(3, 0) = rp.transpose();
  Mq_.block<4, 4>(3, 3).noalias() = G2.transpose() * (terms_.J * G2);
  AD_.noalias() = k.A * inv.Ct;
  Mq_.block(0, 7, 3, m) = AD_;
  Mq_.block(7, 0, m, 3) = AD_.transpose();
  GD_.noalias() = G2.transpose() * terms_.D;
  Mq_.block(3, 7, 4, m) = GD_;
  Mq_.block(7, 3, m, 4) = GD_.transpose();
  Mq_.bottomRightCorner(m, m) = inv.Maa;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) kv[slots[r * n + c]] = Mq_(r, c);
}

double FlexibleInertia::kinetic_energy(const BodyKin& k) {
  evaluate(k);
  const int m = body_.num_modes();
  flex::assemble_body_mass(body_.inertia, terms_, &M6_);
  // T = ½ wᵀ 𝕄 w, w = [v'; ω'; ȧ]
  w_.head<3>() = k.A.transpose() * k.rd;
  w_.segment<3>(3) = 2.0 * G_matrix(k.p) * k.pd;
  w_.tail(m) = ad_;
  Mw_.noalias() = M6_ * w_;
  return 0.5 * w_.dot(Mw_);
}

void FlexibleInertia::set_last_accelerations(const BodyKin& k, const VecX& qdd, const Vec3& gravity) {
  if (!stiffening_) return;
  alpha_local_ = k.A.transpose() * (qdd.segment<3>(block_.r()) - gravity);
  eps_local_ = 2.0 * G_matrix(k.p) * qdd.segment<4>(block_.p());  // ω̇' = 2Gp̈ (Ġṗ = 0)
}

double FlexibleInertia::potential(const BodyKin& k, const Vec3& gravity) {
  evaluate(k);
  double V = -body_.inertia.mass * gravity.dot(k.r) - gravity.dot(k.A * terms_.S);
  for (int i = 0; i < body_.num_modes(); ++i) V += 0.5 * body_.omega2[i] * a_[i] * a_[i];
  return V;
}

}  // namespace gimbal
