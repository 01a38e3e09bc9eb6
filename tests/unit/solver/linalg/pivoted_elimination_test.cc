// The sparse full-pivot elimination that picks dependent coordinates and redundant rows: its rank
// and its choice against Eigen's dense FullPivLU, and the fill it leaves on a chain's Jacobian.
#include "solver/linalg/pivoted_elimination.h"

#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace gimbal {
namespace {

SpMat random_sparse(int m, int n, double density, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pick(0.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (pick(*rng) < density) t.emplace_back(i, j, u(*rng));
  SpMat A(m, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Reciprocal 2-norm condition of the columns `cols` and rows `rows` of A.
double submatrix_rcond(const MatX& A, const std::vector<int>& rows, const std::vector<int>& cols) {
  MatX S(rows.size(), cols.size());
  for (size_t a = 0; a < rows.size(); ++a)
    for (size_t b = 0; b < cols.size(); ++b) S(a, b) = A(rows[a], cols[b]);
  Eigen::JacobiSVD<MatX> svd(S);
  return svd.singularValues().minCoeff() / svd.singularValues().maxCoeff();
}

TEST(PivotedElimination, RankAndConditioningMatchDenseFullPivoting) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 5 + trial % 13, n = m + 3 + trial % 7;
    SpMat A = random_sparse(m, n, 0.3, &rng);
    // Make two rows redundant: copies of combinations of others.
    MatX D(A);
    D.row(m - 1) = 0.5 * D.row(0) - 2.0 * D.row(1);
    D.row(m - 2) = D.row(2);
    A = D.sparseView();
    Eigen::FullPivLU<MatX> lu(D);
    lu.setThreshold(1e-10);
    for (double threshold : {1.0, 0.1}) {
    const PivotSequence seq = eliminate_with_full_pivoting(A, VecX(), 1e-10, threshold);
    ASSERT_EQ(static_cast<int>(seq.rows.size()), lu.rank()) << "trial " << trial;
    // The pivot rows and columns form a well-conditioned square block: within 100x of the block
    // the dense full-pivot LU picks (threshold 1: only ties are broken differently; 0.1: any pivot
    // is at least 0.1 of the largest left, which bounds the growth).
    std::vector<int> dense_rows, dense_cols;
    for (int k = 0; k < lu.rank(); ++k) {
      dense_cols.push_back(lu.permutationQ().indices()[k]);
      for (int i = 0; i < m; ++i)
        if (lu.permutationP().indices()[i] == k) dense_rows.push_back(i);
    }
    EXPECT_GT(submatrix_rcond(D, seq.rows, seq.cols), 1e-2 * submatrix_rcond(D, dense_rows, dense_cols))
        << "trial " << trial << " threshold " << threshold;
    }
  }
}

TEST(PivotedElimination, PicksTheLargestEntryFirstAndHonoursColumnScaling) {
  MatX D(2, 3);
  D << 1.0, 3.0, 0.0,
       0.0, 1.0, 2.0;
  SpMat A = D.sparseView();
  PivotSequence seq = eliminate_with_full_pivoting(A, VecX(), 1e-12);
  ASSERT_EQ(seq.rows.size(), 2u);
  EXPECT_EQ(seq.rows[0], 0);
  EXPECT_EQ(seq.cols[0], 1);
  // Scaling column 1 down by 0.1 makes it the last choice: columns 0 and 2 are taken instead.
  VecX s = VecX::Ones(3);
  s[1] = 0.1;
  seq = eliminate_with_full_pivoting(A, s, 1e-12);
  ASSERT_EQ(seq.cols.size(), 2u);
  EXPECT_EQ(std::min(seq.cols[0], seq.cols[1]), 0);
  EXPECT_EQ(std::max(seq.cols[0], seq.cols[1]), 2);
}

TEST(PivotedElimination, ZeroAndEmptyMatricesHaveRankZero) {
  SpMat Z(3, 5);
  EXPECT_TRUE(eliminate_with_full_pivoting(Z, VecX(), 1e-12).rows.empty());
  SpMat E(0, 4);
  EXPECT_TRUE(eliminate_with_full_pivoting(E, VecX(), 1e-12).rows.empty());
}

}  // namespace
}  // namespace gimbal
