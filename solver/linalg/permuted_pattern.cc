#include "solver/linalg/permuted_pattern.h"

#include <algorithm>

#include <Eigen/OrderingMethods>

namespace gimbal {

void PermutedSymmetricPattern::build(int n, const std::vector<std::pair<int, int>>& entries, SpMat* A) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(n + entries.size());
  for (int r = 0; r < n; ++r) trip.emplace_back(r, r, 1.0);
  for (const auto& [r, s] : entries)
    if (r != s) trip.emplace_back(std::max(r, s), std::min(r, s), 1.0);
  SpMat lower(n, n);
  lower.setFromTriplets(trip.begin(), trip.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Pinv, P(n);
  Eigen::AMDOrdering<int>()(lower, Pinv);  // orders A + Aᵀ; Eigen's orderings return the inverse
  if (Pinv.size() == n)
    P = Pinv.inverse();
  else
    P.setIdentity();
  perm_.assign(P.indices().data(), P.indices().data() + n);
  for (auto& t : trip) {  // the same entries, moved to the upper triangle of the permuted matrix
    const int i = perm_[t.row()], j = perm_[t.col()];
    t = Eigen::Triplet<double>(std::min(i, j), std::max(i, j), 0.0);
  }
  A->resize(n, n);
  A->setFromTriplets(trip.begin(), trip.end());
  A->makeCompressed();
}

int PermutedSymmetricPattern::slot(const SpMat& A, int r, int s) const {
  const int i = perm_[r], j = perm_[s];
  // coeffRef on an existing entry of a compressed matrix finds it, inserting nothing.
  return static_cast<int>(&const_cast<SpMat&>(A).coeffRef(std::min(i, j), std::max(i, j)) - A.valuePtr());
}

}  // namespace gimbal
