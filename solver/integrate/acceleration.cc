#include "solver/integrate/acceleration.h"

#include <algorithm>
#include <utility>

#include <Eigen/OrderingMethods>

#include "solver/math/euler_params.h"

namespace gimbal {

void SchurAccelerationSolver::setup() {
  const SpMat& J = sys_->Phi_q();
  const int nb = sys_->num_coords() / 7, m = sys_->num_rows();
  rows_.assign(nb, {});
  value_index_.assign(nb, {});
  // Every row touching a body has structural entries in all 7 of its columns, in the same order.
  const int* outer = J.outerIndexPtr();
  const int* inner = J.innerIndexPtr();
  for (int b = 0; b < nb; ++b) {
    const int count = outer[7 * b + 1] - outer[7 * b];
    for (int k = 0; k < count; ++k) {
      rows_[b].push_back(inner[outer[7 * b] + k]);
      std::array<int, 7> idx;
      for (int c = 0; c < 7; ++c) idx[c] = outer[7 * b + c] + k;
      value_index_[b].push_back(idx);
    }
  }
  // The pattern of the rows' shared bodies (lower triangle, Φ_q's row order), then its
  // fill-reducing order, fixed once per row set: A_ is stored permuted (upper triangle), so that
  // the factorization reads it in place with no permutation per call.
  std::vector<Eigen::Triplet<double>> trip;
  for (int r = 0; r < m; ++r) trip.emplace_back(r, r, 1.0);
  for (int b = 0; b < nb; ++b)
    for (int r : rows_[b])
      for (int s : rows_[b])
        if (r > s) trip.emplace_back(r, s, 1.0);
  SpMat lower(m, m);
  lower.setFromTriplets(trip.begin(), trip.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Pinv, P(m);
  Eigen::AMDOrdering<int>()(lower, Pinv);  // orders A + Aᵀ; Eigen's orderings return the inverse
  if (Pinv.size() == m)
    P = Pinv.inverse();
  else
    P.setIdentity();
  perm_.assign(P.indices().data(), P.indices().data() + m);
  auto upper = [&](int r, int s) { return std::make_pair(std::min(perm_[r], perm_[s]), std::max(perm_[r], perm_[s])); };
  for (auto& t : trip) {  // the same entries, moved to the upper triangle of the permuted matrix
    const auto [i, j] = upper(t.row(), t.col());
    t = Eigen::Triplet<double>(i, j, 0.0);
  }
  A_.resize(m, m);
  A_.setFromTriplets(trip.begin(), trip.end());
  A_.makeCompressed();
  diag_slot_.resize(m);
  for (int r = 0; r < m; ++r) diag_slot_[r] = static_cast<int>(&A_.coeffRef(perm_[r], perm_[r]) - A_.valuePtr());
  row_offset_.assign(nb + 1, 0);
  pair_terms_.clear();
  for (int b = 0; b < nb; ++b) {
    const int k = static_cast<int>(rows_[b].size());
    row_offset_[b + 1] = row_offset_[b] + k;
    for (int a = 0; a < k; ++a)
      for (int c = 0; c < k; ++c)
        if (rows_[b][a] >= rows_[b][c]) {  // each pair of rows once
          const auto [i, j] = upper(rows_[b][a], rows_[b][c]);
          pair_terms_.push_back({row_offset_[b] + a, row_offset_[b] + c,
                                 static_cast<int>(&A_.coeffRef(i, j) - A_.valuePtr())});
        }
  }
  rhs_perm_.resize(m);
  lambda_perm_.resize(m);
  y_.assign(row_offset_[nb], Eigen::Matrix<double, 7, 1>::Zero());
  phi_.assign(row_offset_[nb], Eigen::Matrix<double, 7, 1>::Zero());
  Mpp_inv_.assign(nb, Mat4::Identity());
  ldlt_.analyzePattern(A_);
  version_ = sys_->pattern_version();
}

bool SchurAccelerationSolver::solve(const VecX& g, VecX* qdd, VecX* lambda, bool regularize) {
  if (version_ != sys_->pattern_version()) setup();
  const Model& model = sys_->model();
  const int nb = sys_->num_coords() / 7, m = sys_->num_rows();
  const double* val = sys_->Phi_q().valuePtr();
  g_hat_ = g;
  minv_g_.resize(7 * nb);
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
  rhs_ = -sys_->gamma();
  for (int b = 0; b < nb; ++b) {
    const Body& body = model.bodies[b];
    const BodyKin& k = sys_->kin(b);
    // M̂_pp = 4GᵀJ'G + 4w ppᵀ (normalization row 2pᵀ, weight w ~ the body's mean moment);
    // ĝ_p = g_p + 2p w γ_n with γ_n = −2ṗᵀṗ
    const double w = std::max(body.J_local.trace() / 3.0, 1e-300);
    const Mat34 G = G_matrix(k.p);
    const Mat4 Mpp = 4.0 * G.transpose() * body.J_local * G + 4.0 * w * k.p * k.p.transpose();
    Mpp_inv_[b] = Mpp.inverse();
    g_hat_.segment<4>(7 * b + 3) -= 4.0 * w * k.pd.squaredNorm() * k.p;
    minv_g_.segment<3>(7 * b) = g_hat_.segment<3>(7 * b) / body.mass;
    minv_g_.segment<4>(7 * b + 3) = Mpp_inv_[b] * g_hat_.segment<4>(7 * b + 3);
    const int kr = static_cast<int>(rows_[b].size());
    for (int a = 0; a < kr; ++a) {
      Eigen::Matrix<double, 7, 1>& phi = phi_[row_offset_[b] + a];
      for (int c = 0; c < 7; ++c) phi[c] = val[value_index_[b][a][c]];
      Eigen::Matrix<double, 7, 1>& y = y_[row_offset_[b] + a];
      y.head<3>() = phi.head<3>() / body.mass;
      y.tail<4>() = Mpp_inv_[b] * phi.tail<4>();
      rhs_[rows_[b][a]] += phi.dot(minv_g_.segment<7>(7 * b));
    }
  }
  // A += φ_a · M̂⁻¹φ_c for each pair of rows sharing a body, each pair once.
  double* av = A_.valuePtr();
  for (const PairTerm& p : pair_terms_) av[p.slot] += phi_[p.a].dot(y_[p.c]);
  if (regularize && m > 0) {
    double dmax = 0;
    for (int r = 0; r < m; ++r) dmax = std::max(dmax, av[diag_slot_[r]]);
    for (int r = 0; r < m; ++r) av[diag_slot_[r]] += 1e-9 * dmax;
  }
  ldlt_.factorize(A_);
  if (ldlt_.info() != Eigen::Success) return false;
  // Near a singular configuration the Schur matrix loses rank (its condition is that of Φ_q
  // squared): hand over to the pivoting LU of the augmented matrix well before that.
  const auto& D = ldlt_.vectorD();
  if (!regularize && m > 0 && D.minCoeff() <= 1e-8 * D.cwiseAbs().maxCoeff()) return false;
  for (int r = 0; r < m; ++r) rhs_perm_[perm_[r]] = rhs_[r];
  lambda_perm_ = ldlt_.solve(rhs_perm_);
  lambda->resize(m);
  for (int r = 0; r < m; ++r) (*lambda)[r] = lambda_perm_[perm_[r]];
  // q̈ = M̂⁻¹ (ĝ − Φ_qᵀ λ)
  qdd->resize(7 * nb);
  for (int b = 0; b < nb; ++b) {
    Eigen::Matrix<double, 7, 1> acc = minv_g_.segment<7>(7 * b);
    for (size_t a = 0; a < rows_[b].size(); ++a) acc -= (*lambda)[rows_[b][a]] * y_[row_offset_[b] + a];
    qdd->segment<7>(7 * b) = acc;
  }
  return qdd->allFinite() && lambda->allFinite();
}

}  // namespace gimbal
