// KluSolver: KLU's fresh factorization and the fixed-pivot refactorization and solves on its
// factors (linalg/fixed_pivot_lu.h), against dense LU, on random sparse matrices with a block
// triangular form (several diagonal blocks and entries above them), after new values on the same
// pattern, and where the old pivots no longer serve.
#include "solver/linalg/klu_solver.h"

#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace gimbal {
namespace {

// A random n×n matrix made of diagonal blocks (sizes 1 … 5, dense-ish and nonsingular) with sparse
// entries above them, rows and columns then shuffled: KLU's BTF step has blocks to find.
MatX random_block_triangular(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pick(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, 5);
  MatX A = MatX::Zero(n, n);
  for (int k = 0; k < n;) {
    const int s = std::min(size(*rng), n - k);
    for (int i = k; i < k + s; ++i) {
      for (int j = k; j < k + s; ++j)
        if (pick(*rng) < 0.8) A(i, j) = u(*rng);
      A(i, i) += 3.0 * (pick(*rng) < 0.5 ? 1.0 : -1.0);  // away from singular
      for (int j = k + s; j < n; ++j)
        if (pick(*rng) < 0.1) A(i, j) = u(*rng);
    }
    k += s;
  }
  std::vector<int> rows(n), cols(n);
  for (int i = 0; i < n; ++i) rows[i] = cols[i] = i;
  std::shuffle(rows.begin(), rows.end(), *rng);
  std::shuffle(cols.begin(), cols.end(), *rng);
  MatX B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = A(rows[i], cols[j]);
  return B;
}

SpMat pattern_of(const MatX& A) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < A.cols(); ++j)
    for (int i = 0; i < A.rows(); ++i)
      if (A(i, j) != 0) t.emplace_back(i, j, A(i, j));
  SpMat S(A.rows(), A.cols());
  S.setFromTriplets(t.begin(), t.end());
  S.makeCompressed();
  return S;
}

// New values on S's pattern from the dense B.
void set_values(const MatX& B, SpMat* S) {
  for (int j = 0; j < S->outerSize(); ++j)
    for (SpMat::InnerIterator it(*S, j); it; ++it) it.valueRef() = B(it.row(), j);
}

void expect_solves(const KluSolver& klu, const MatX& A, std::mt19937* rng, const char* what) {
  const int n = static_cast<int>(A.rows());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX b(n);
  for (int i = 0; i < n; ++i) b[i] = u(*rng);
  const Eigen::FullPivLU<MatX> lu(A);
  VecX x = b;
  klu.solve(&x);
  const VecX x_ref = lu.solve(b);
  EXPECT_LE((x - x_ref).cwiseAbs().maxCoeff(), 1e-11 * (1.0 + x_ref.cwiseAbs().maxCoeff())) << what;
  VecX z = b;
  klu.solve_transposed(&z);
  const VecX z_ref = A.transpose().fullPivLu().solve(b);
  EXPECT_LE((z - z_ref).cwiseAbs().maxCoeff(), 1e-11 * (1.0 + z_ref.cwiseAbs().maxCoeff())) << what;
}

TEST(KluSolver, FactorsRefactorsAndSolvesBlockTriangularMatrices) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 29;
    const MatX A = random_block_triangular(n, &rng);
    SpMat S = pattern_of(A);
    KluSolver klu;
    klu.analyze(S);
    ASSERT_TRUE(klu.factor(S)) << "trial " << trial;
    expect_solves(klu, A, &rng, "fresh");
    // Values moved by up to 5 %: the old pivots still serve (a refactorization).
    MatX B = A;
    std::uniform_real_distribution<double> wiggle(0.95, 1.05);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) B(i, j) *= wiggle(rng);
    set_values(B, &S);
    ASSERT_TRUE(klu.factor(S)) << "trial " << trial;
    expect_solves(klu, B, &rng, "refactored");
    // The pivot ratio is min/max |u_jj| of some LU of B: at most 1, and positive.
    EXPECT_GT(klu.pivot_ratio(), 0.0);
    EXPECT_LE(klu.pivot_ratio(), 1.0);
  }
}

TEST(KluSolver, RepivotsWhereTheOldPivotsNoLongerServe) {
  // [[1, 1], [1, 0]] factors with pivot a00 = 1 (no row exchange needed). With a00 → 1e-20 the old
  // order would divide by it (pivot growth 1e20): the factorization must pivot afresh.
  MatX A(2, 2);
  A << 1.0, 1.0, 1.0, 0.5;
  SpMat S = pattern_of(A);
  KluSolver klu;
  klu.analyze(S);
  ASSERT_TRUE(klu.factor(S));
  std::mt19937 rng(1);
  expect_solves(klu, A, &rng, "fresh");
  MatX B = A;
  B(0, 0) = 1e-20;
  set_values(B, &S);
  ASSERT_TRUE(klu.factor(S));
  expect_solves(klu, B, &rng, "repivoted");
  EXPECT_GT(klu.pivot_ratio(), 1e-3);  // the fresh pivots are 1 and about 1, not 1e-20
}

TEST(KluSolver, ReportsASingularMatrix) {
  MatX A(3, 3);
  A << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // row 2 = 2 · row 1
  SpMat S = pattern_of(A);
  KluSolver klu;
  klu.analyze(S);
  EXPECT_FALSE(klu.factor(S));
}

}  // namespace
}  // namespace gimbal
