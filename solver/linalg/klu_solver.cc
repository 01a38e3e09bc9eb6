#include "solver/linalg/klu_solver.h"

#include <klu.h>

#include "solver/core/errors.h"

namespace gimbal {

struct KluSolver::Impl {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  int n = 0;
  SpMat A_copy;  // KLU reads the pattern through raw pointers; keep them alive and stable
  int refactors_since_check = 0;  // refactorizations since the pivot growth was last checked
  double rcond_at_check = 0;      // the pivot ratio then

  Impl() {
    klu_defaults(&common);
    // No row scaling: Φ_u and K are assembled in consistent units with O(1) entries, and the
    // scaling pass cost 9 % of the 64-link chain benchmark's instructions (callgrind).
    common.scale = -1;
  }
  ~Impl() { release(); }
  void release_numeric() {
    if (numeric) klu_free_numeric(&numeric, &common);
    numeric = nullptr;
  }
  void release() {
    release_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
    symbolic = nullptr;
  }
};

KluSolver::KluSolver() : impl_(std::make_unique<Impl>()) {}
KluSolver::~KluSolver() = default;

bool KluSolver::analyzed() const { return impl_->symbolic != nullptr; }

double KluSolver::pivot_ratio() const { return impl_->numeric ? impl_->common.rcond : 0.0; }

void KluSolver::analyze(const SpMat& A) {
  GIMBAL_DEMAND(A.rows() == A.cols() && A.isCompressed());
  impl_->release();
  impl_->n = static_cast<int>(A.rows());
  impl_->A_copy = A;
  impl_->symbolic = klu_analyze(impl_->n, const_cast<int*>(impl_->A_copy.outerIndexPtr()),
                                const_cast<int*>(impl_->A_copy.innerIndexPtr()), &impl_->common);
  GIMBAL_DEMAND(impl_->symbolic != nullptr);
}

bool KluSolver::factor(const SpMat& A, bool check_growth) {
  GIMBAL_DEMAND(impl_->symbolic && A.rows() == impl_->n);
  int* Ap = const_cast<int*>(A.outerIndexPtr());
  int* Ai = const_cast<int*>(A.innerIndexPtr());
  double* Ax = const_cast<double*>(A.valuePtr());
  Impl& m = *impl_;
  if (m.numeric) {
    // Refactor with the old pivots; accept while the pivots stay away from 0 and the reciprocal
    // pivot growth stays healthy. The growth (a pass over A and U, 4 % of the 64-link chain's
    // instructions when done at every refactorization) moves with the matrix, slowly: it is
    // checked at every 4th refactorization, and at once when the pivot ratio falls by 30 %.
    if (klu_refactor(Ap, Ai, Ax, m.symbolic, m.numeric, &m.common) &&
        klu_rcond(m.symbolic, m.numeric, &m.common) && m.common.rcond > 1e-14) {
      const bool check = check_growth && (++m.refactors_since_check >= 4 || m.common.rcond < 0.7 * m.rcond_at_check);
      if (!check) return true;
      if (klu_rgrowth(Ap, Ai, Ax, m.symbolic, m.numeric, &m.common) && m.common.rgrowth > 1e-8) {
        m.refactors_since_check = 0;
        m.rcond_at_check = m.common.rcond;
        return true;
      }
    }
    m.release_numeric();
  }
  m.numeric = klu_factor(Ap, Ai, Ax, m.symbolic, &m.common);
  if (!m.numeric) return false;
  klu_rcond(m.symbolic, m.numeric, &m.common);
  m.refactors_since_check = 0;  // fresh pivots
  m.rcond_at_check = m.common.rcond;
  return m.common.status == KLU_OK && m.common.rcond > 1e-15;
}

void KluSolver::solve(VecX* b) const {
  GIMBAL_DEMAND(impl_->numeric && b->size() == impl_->n);
  klu_solve(impl_->symbolic, impl_->numeric, impl_->n, 1, b->data(), &impl_->common);
}

void KluSolver::solve_transposed(VecX* b) const {
  GIMBAL_DEMAND(impl_->numeric && b->size() == impl_->n);
  klu_tsolve(impl_->symbolic, impl_->numeric, impl_->n, 1, b->data(), &impl_->common);
}

}  // namespace gimbal
