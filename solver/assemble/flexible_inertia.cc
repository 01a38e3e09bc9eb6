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
  M6_ = MatX::Zero(6 + m, 6 + m);
  L_ = MatX::Zero(6 + m, 7 + m);
  L_.bottomRightCorner(m, m).setIdentity();
  ML_ = MatX::Zero(6 + m, 7 + m);
  Mq_ = MatX::Zero(7 + m, 7 + m);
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
  flex::evaluate_ffrf(body_.inertia, a_, ad_, v_local, w_local, &terms_);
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
  flex::assemble_body_mass(body_.inertia, terms_, &M6_);
  L_.topLeftCorner<3, 3>() = k.A.transpose();
  L_.block<3, 4>(3, 3) = 2.0 * G_matrix(k.p);
  ML_.noalias() = M6_ * L_;
  Mq_.noalias() = L_.transpose() * ML_;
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
