#include "solver/linalg/klu_solver.h"

#include <klu.h>

#include <algorithm>

#include "solver/core/errors.h"
#include "solver/linalg/fixed_pivot_lu.h"

namespace gimbal {

struct KluSolver::Impl {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  int n = 0;
  SpMat A_copy;  // KLU reads the pattern through raw pointers; keep them alive and stable
  LuFactors factors;  // klu_extract's output (buffers kept)
  FixedPivotLu lu;    // refactorizations and solves with KLU's last pivots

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
    lu.clear();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
    symbolic = nullptr;
  }
};

KluSolver::KluSolver() : impl_(std::make_unique<Impl>()) {}
KluSolver::~KluSolver() = default;

bool KluSolver::analyzed() const { return impl_->symbolic != nullptr; }

bool KluSolver::factored() const { return impl_->lu.ready(); }

double KluSolver::pivot_ratio() const { return impl_->lu.ready() ? impl_->lu.pivot_ratio() : 0.0; }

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
  Impl& m = *impl_;
  // Refactor with the last pivots; accept while the pivots stay away from 0 and the reciprocal
  // pivot growth (computed with the refactorization) stays healthy.
  if (m.lu.ready() && m.lu.refactor(A) && m.lu.pivot_ratio() > 1e-14 &&
      (!check_growth || m.lu.reciprocal_growth() > 1e-8))
    return true;
  // Fresh pivots by KLU; its factors then go to the refactorization.
  m.lu.clear();
  int* Ap = const_cast<int*>(A.outerIndexPtr());
  int* Ai = const_cast<int*>(A.innerIndexPtr());
  double* Ax = const_cast<double*>(A.valuePtr());
  m.release_numeric();
  m.numeric = klu_factor(Ap, Ai, Ax, m.symbolic, &m.common);
  if (!m.numeric) return false;
  if (m.common.status != KLU_OK) {
    m.release_numeric();
    return false;
  }
  LuFactors& f = m.factors;
  const int n = m.n;
  f.n = n;
  f.Lp.resize(n + 1);
  f.Up.resize(n + 1);
  f.Fp.resize(n + 1);
  f.Li.resize(m.numeric->lnz);
  f.Lx.resize(m.numeric->lnz);
  f.Ui.resize(m.numeric->unz);
  f.Ux.resize(m.numeric->unz);
  f.Fi.resize(std::max(m.numeric->nzoff, 1));
  f.Fx.resize(std::max(m.numeric->nzoff, 1));
  f.P.resize(n);
  f.Q.resize(n);
  f.Rs.assign(n, 1.0);
  f.blocks.resize(n + 1);
  const bool ok = klu_extract(m.numeric, m.symbolic, f.Lp.data(), f.Li.data(), f.Lx.data(), f.Up.data(),
                              f.Ui.data(), f.Ux.data(), f.Fp.data(), f.Fi.data(), f.Fx.data(), f.P.data(),
                              f.Q.data(), f.Rs.data(), f.blocks.data(), &m.common);
  f.blocks.resize(m.symbolic->nblocks + 1);
  m.release_numeric();
  if (!ok) return false;
  m.lu.set(A, f);
  return m.lu.pivot_ratio() > 1e-15;
}

void KluSolver::solve(VecX* b) const {
  GIMBAL_DEMAND(impl_->lu.ready() && b->size() == impl_->n);
  impl_->lu.solve(b);
}

void KluSolver::solve_transposed(VecX* b) const {
  GIMBAL_DEMAND(impl_->lu.ready() && b->size() == impl_->n);
  impl_->lu.solve_transposed(b);
}

}  // namespace gimbal
