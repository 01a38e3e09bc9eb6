#include "solver/integrate/partition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solver/linalg/pivoted_elimination.h"

namespace gimbal {

namespace {
std::string format_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

Partition partition_coordinates(const SpMat& Phi_q, double rank_tolerance,
                                std::vector<int>* redundant_rows) {
  // Euler-parameter columns are scaled down so that full pivoting takes Cartesian coordinates as
  // dependent wherever a constraint allows it. A spherical joint then fixes r and one e per body,
  // and the rotations stay independent: Φ_u = [−I, −b_k; 0, 2e_k] is well conditioned for any
  // attitude (|e_k| ≥ ½ for the largest component), where a choice by magnitude alone can take
  // three e's whose block is singular for a rotation about the joint point.
  const int m = static_cast<int>(Phi_q.rows()), n = static_cast<int>(Phi_q.cols());
  VecX scale = VecX::Ones(n);
  for (int c = 0; c < n; ++c)
    if (c % 7 >= 3) scale[c] = 0.1;
  const PivotSequence seq = eliminate_with_full_pivoting(Phi_q, scale, rank_tolerance);
  // Pivot columns are the dependent coordinates ([P84]: "double pivoting" on the Jacobian).
  Partition part;
  std::vector<bool> is_dep(n, false), is_pivot_row(m, false);
  for (int c : seq.cols) is_dep[c] = true;
  for (int r : seq.rows) is_pivot_row[r] = true;
  for (int c = 0; c < n; ++c) (is_dep[c] ? part.dependent : part.independent).push_back(c);
  if (redundant_rows) {  // rows never used as pivots depend on the others
    redundant_rows->clear();
    for (int r = 0; r < m; ++r)
      if (!is_pivot_row[r]) redundant_rows->push_back(r);
  }
  return part;
}

PartitionedSolver::PartitionedSolver(MultibodySystem* system) : sys_(system), schur_(system) {}

void PartitionedSolver::set_partition(const Partition& partition) {
  partition_ = partition;
  const SpMat& J = sys_->Phi_q();
  const int m = static_cast<int>(J.rows()), n = static_cast<int>(J.cols());
  std::vector<Eigen::Triplet<double>> trip;
  for (int col = 0; col < J.outerSize(); ++col)
    for (SpMat::InnerIterator it(J, col); it; ++it) trip.emplace_back(it.row(), col, 0.0);
  for (size_t k = 0; k < partition.independent.size(); ++k)
    trip.emplace_back(m + static_cast<int>(k), partition.independent[k], 1.0);
  S_.resize(n, n);
  S_.setFromTriplets(trip.begin(), trip.end());
  S_.makeCompressed();
  S_phi_slot_.assign(J.nonZeros(), -1);
  for (int col = 0; col < J.outerSize(); ++col)
    for (SpMat::InnerIterator it(J, col); it; ++it)
      S_phi_slot_[&it.value() - J.valuePtr()] = static_cast<int>(&S_.coeffRef(it.row(), col) - S_.valuePtr());
  S_solver_.analyze(S_);
  S_factored_ = false;
  rhs_ = VecX::Zero(n);
}

void PartitionedSolver::fill_S() {
  const SpMat& J = sys_->Phi_q();
  const double* jv = J.valuePtr();
  double* sv = S_.valuePtr();
  for (Eigen::Index e = 0; e < J.nonZeros(); ++e) sv[S_phi_slot_[e]] = jv[e];
}

bool PartitionedSolver::factor_S(std::string* why) {
  fill_S();
  S_factored_ = S_solver_.factor(S_);
  if (!S_factored_ && why) *why = "the dependent-coordinate Jacobian Φ_u is singular";
  return S_factored_;
}

bool PartitionedSolver::solve_positions(double t, VecX* q, const VecX& qd, std::string* why) {
  const int m = sys_->num_rows();
  const VecX no_states;
  double last_norm = INFINITY, last_step = INFINITY;
  for (int it = 0; it <= max_newton_iterations; ++it) {
    sys_->set_state(t, *q, qd, no_states);
    sys_->evaluate_constraints(true, false);
    const VecX& Phi = sys_->Phi();
    Eigen::Index worst = 0;
    const double norm = m ? Phi.cwiseAbs().maxCoeff(&worst) : 0.0;
    if (!std::isfinite(norm)) break;
    if (norm <= position_tolerance) {
      // One more correction with the factorization at hand: it costs a solve, and it takes the
      // residual from the tolerance down to rounding, so the derivative the integrator sees is a
      // function of y alone, not of where Newton started (noise that tight tolerances notice).
      if (m > 0 && norm > 0 && (S_factored_ || factor_S(nullptr))) {
        rhs_.setZero();
        rhs_.head(m) = -Phi;
        S_solver_.solve(&rhs_);
        *q += rhs_;
      }
      return true;
    }
    // At machine precision already: the last update was at the rounding level of q.
    if (it > 0 && last_step <= 1e-15 * (1.0 + q->cwiseAbs().maxCoeff()) && norm <= 1e3 * position_tolerance) return true;
    // Modified Newton: keep the factorization while it contracts fast; refactor otherwise.
    if (!S_factored_ || norm > 0.25 * last_norm || it == 0) {
      if (!factor_S(why)) return false;
    }
    last_norm = norm;
    rhs_.setZero();
    rhs_.head(m) = -Phi;
    S_solver_.solve(&rhs_);
    *q += rhs_;
    last_step = rhs_.cwiseAbs().maxCoeff();
    if (it == max_newton_iterations - 1 && why)
      *why = "Newton-Raphson on the dependent coordinates did not converge (|Φ| = " + format_g(norm) +
             "); largest residual in " + sys_->row_label(static_cast<int>(worst));
  }
  if (why && why->empty()) *why = "Newton-Raphson on the dependent coordinates diverged";
  return false;
}

bool PartitionedSolver::solve_velocities(double t, const VecX& q, VecX* qd) {
  // S q̇ = [ν; v̇] with S refactored at the converged positions, so q̇ satisfies Φ_q q̇ = ν exactly.
  const int m = sys_->num_rows();
  sys_->set_state(t, q, *qd, VecX());
  sys_->evaluate_constraints(true, true);
  if (!factor_S(nullptr)) return false;
  rhs_.head(m) = sys_->nu();
  for (size_t k = 0; k < partition_.independent.size(); ++k)
    rhs_[m + static_cast<int>(k)] = (*qd)[partition_.independent[k]];
  S_solver_.solve(&rhs_);
  *qd = rhs_;
  return qd->allFinite();
}

bool PartitionedSolver::solve_accelerations(double t, const VecX& q, const VecX& qd, const VecX& c,
                                            VecX* qdd, VecX* lambda) {
  const int n = sys_->num_coords(), m = sys_->num_rows();
  sys_->set_state(t, q, qd, c);
  sys_->evaluate_constraints(true, true);
  sys_->evaluate_forces(&g_);
  // The Schur complement is the fast path; near a singular configuration (not positive definite)
  // the augmented matrix is factored by KLU instead.
  if (schur_.solve(g_, qdd, lambda)) return true;
  sys_->fill_augmented();
  if (K_version_ != sys_->pattern_version()) {  // symbolic analysis once per row set
    K_solver_.analyze(sys_->augmented());
    K_version_ = sys_->pattern_version();
  }
  if (!K_solver_.factor(sys_->augmented())) return false;
  x_.resize(n + m);  // no reallocation once sized
  x_.head(n) = g_;
  x_.tail(m) = sys_->gamma();
  K_solver_.solve(&x_);
  if (!x_.allFinite()) return false;
  *qdd = x_.head(n);
  *lambda = x_.tail(m);
  return true;
}

bool PartitionedSolver::solve_accelerations_regularized(double t, const VecX& q, const VecX& qd,
                                                        const VecX& c, VecX* qdd, VecX* lambda) {
  sys_->set_state(t, q, qd, c);
  sys_->evaluate_constraints(true, true);
  sys_->evaluate_forces(&g_);
  return schur_.solve(g_, qdd, lambda, /*regularize=*/true);
}

}  // namespace gimbal
