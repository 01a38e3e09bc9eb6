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
  if (impl_->numeric) {
    // Refactor with the old pivots; accept when the reciprocal pivot growth stays healthy.
    if (klu_refactor(Ap, Ai, Ax, impl_->symbolic, impl_->numeric, &impl_->common) &&
        (!check_growth || (klu_rgrowth(Ap, Ai, Ax, impl_->symbolic, impl_->numeric, &impl_->common) &&
                           impl_->common.rgrowth > 1e-8)) &&
        klu_rcond(impl_->symbolic, impl_->numeric, &impl_->common) && impl_->common.rcond > 1e-14)
      return true;
    impl_->release_numeric();
  }
  impl_->numeric = klu_factor(Ap, Ai, Ax, impl_->symbolic, &impl_->common);
  if (!impl_->numeric) return false;
  klu_rcond(impl_->symbolic, impl_->numeric, &impl_->common);
  return impl_->common.status == KLU_OK && impl_->common.rcond > 1e-15;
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
