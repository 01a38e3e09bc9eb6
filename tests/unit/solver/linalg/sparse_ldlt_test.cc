// The fixed-pattern sparse LDLᵀ: its factors and solves against Eigen's dense LDLᵀ and the matrix
// itself, on random sparse positive definite and quasi-definite matrices with fill, on a
// refactorization with new values, and its report of a zero pivot.
#include "solver/linalg/sparse_ldlt.h"

#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

namespace gimbal {
namespace {

// A random symmetric n×n pattern (density `density`, diagonal always present), values making it
// positive definite (diagonally dominant) or, with `negative_tail` rows, quasi-definite.
MatX random_symmetric(int n, double density, int negative_tail, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pick(0.0, 1.0);
  MatX A = MatX::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < i; ++j)
      if (pick(*rng) < density) A(i, j) = A(j, i) = u(*rng);
  for (int i = 0; i < n; ++i) {
    const double dominance = A.row(i).cwiseAbs().sum() + 0.5 + pick(*rng);
    A(i, i) = i >= n - negative_tail ? -dominance : dominance;
  }
  return A;
}

// The upper triangle of A's nonzero pattern, with the diagonal always stored.
SpMat upper_of(const MatX& A) {
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < A.cols(); ++c)
    for (int r = 0; r <= c; ++r)
      if (r == c || A(r, c) != 0) t.emplace_back(r, c, A(r, c));
  SpMat U(A.rows(), A.cols());
  U.setFromTriplets(t.begin(), t.end());
  U.makeCompressed();
  return U;
}

TEST(SparseLdlt, SolvesRandomDefiniteMatricesWithFill) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 37;
    const int negative_tail = trial % 3 == 0 ? n / 3 : 0;
    const MatX A = random_symmetric(n, 0.15 + 0.05 * (trial % 4), negative_tail, &rng);
    const SpMat U = upper_of(A);
    SparseLdlt ldlt;
    ldlt.analyze(U);
    ASSERT_TRUE(ldlt.factorize(U)) << "trial " << trial;
    // D against the dense LDLᵀ without pivoting: d_k = det(A_k) / det(A_{k−1}).
    for (int k = 0; k < n; ++k) {
      const double det_k = A.topLeftCorner(k + 1, k + 1).determinant();
      const double det_km1 = k == 0 ? 1.0 : A.topLeftCorner(k, k).determinant();
      EXPECT_NEAR(ldlt.vectorD()[k], det_k / det_km1, 1e-10 * std::abs(det_k / det_km1)) << "trial " << trial << " k " << k;
    }
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    VecX b(n);
    for (int i = 0; i < n; ++i) b[i] = u(rng);
    VecX x = b;
    ldlt.solve(&x);
    const VecX x_dense = A.fullPivLu().solve(b);
    EXPECT_LE((x - x_dense).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + x_dense.cwiseAbs().maxCoeff())) << "trial " << trial;
    EXPECT_LE((A * x - b).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial;
  }
}

TEST(SparseLdlt, RefactorsNewValuesOnTheSamePattern) {
  std::mt19937 rng(3);
  const int n = 30;
  const MatX A = random_symmetric(n, 0.2, 0, &rng);
  SpMat U = upper_of(A);
  SparseLdlt ldlt;
  ldlt.analyze(U);
  ASSERT_TRUE(ldlt.factorize(U));
  // New values on the same pattern: scaled and shifted.
  MatX B = 2.0 * A;
  B.diagonal().array() += 1.0;
  SpMat V = U;
  for (int c = 0; c < n; ++c)
    for (SpMat::InnerIterator it(V, c); it; ++it) it.valueRef() = B(it.row(), c);
  ASSERT_TRUE(ldlt.factorize(V));
  const VecX b = VecX::LinSpaced(n, -1.0, 2.0);
  VecX x = b;
  ldlt.solve(&x);
  EXPECT_LE((B * x - b).cwiseAbs().maxCoeff(), 1e-13);
  // The same factors as a fresh analysis of the new values.
  SparseLdlt fresh;
  fresh.analyze(V);
  ASSERT_TRUE(fresh.factorize(V));
  EXPECT_EQ((fresh.vectorD() - ldlt.vectorD()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SparseLdlt, ReportsAZeroPivot) {
  // [[1, 1], [1, 1]]: d_1 = 1 − 1·1 = 0.
  MatX A(2, 2);
  A << 1, 1, 1, 1;
  const SpMat U = upper_of(A);
  SparseLdlt ldlt;
  ldlt.analyze(U);
  EXPECT_FALSE(ldlt.factorize(U));
}

}  // namespace
}  // namespace gimbal
