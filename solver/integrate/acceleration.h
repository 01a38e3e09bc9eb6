#pragma once
// Accelerations and Lagrange multipliers by the Schur complement of the augmented system
// [M Φ_qᵀ; Φ_q 0][q̈; λ] = [g; γ] ([P84] eqs. 20, 30). M is block diagonal but singular (4GᵀJ'G
// has p in its null space), so each body's normalization row is added to its own block:
//   M̂ = M + Φ_nᵀ W Φ_n,  ĝ = g + Φ_nᵀ W γ_n      (Φ_n q̈ = γ_n holds, so q̈ and λ are unchanged)
// which makes M̂ symmetric positive definite. Then (Φ_q M̂⁻¹ Φ_qᵀ) λ = Φ_q M̂⁻¹ ĝ − γ is sparse,
// symmetric positive definite (redundant rows are removed), with the pattern of the body-sharing
// graph of the rows: a sparse LDLᵀ with its symbolic analysis done once per row set. For a chain
// it is banded, and the cost grows linearly with the number of bodies.
#include <vector>

#include <Eigen/SparseCholesky>

#include "solver/assemble/system.h"

namespace gimbal {

class SchurAccelerationSolver {
 public:
  explicit SchurAccelerationSolver(const MultibodySystem* system) : sys_(system) {}
  // At the system's current state, with Φ_q and γ evaluated and g the generalized forces.
  // Returns false when the Schur matrix is not positive definite (a singular configuration).
  // With regularize, ε·max(diag) is added to the Schur matrix's diagonal (ε = 1e-9): λ stays
  // bounded along the direction in which Φ_q loses rank at a singular position, at the price of
  // Φ_q q̈ − γ = −ε λ there (used only while bridging a singular position).
  bool solve(const VecX& g, VecX* qdd, VecX* lambda, bool regularize = false);

 private:
  void setup();
  const MultibodySystem* sys_;
  int version_ = -1;
  // Per body: the rows that touch it and, per row, the index of its 7 Φ_q values.
  std::vector<std::vector<int>> rows_;
  std::vector<std::vector<std::array<int, 7>>> value_index_;
  std::vector<int> row_offset_;               // per body: offset of its rows in y_
  std::vector<int> perm_;                     // row r of Φ_q is row perm_[r] of A (AMD order)
  std::vector<int> diag_slot_;                // per row: its diagonal slot in A
  SpMat A_;                                   // upper triangle of P Φ_q M̂⁻¹ Φ_qᵀ Pᵀ
  Eigen::SimplicialLDLT<SpMat, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
  struct PairTerm {
    int a, c;   // indices in phi_ / y_ (same body)
    int slot;   // value slot in A_
  };
  std::vector<PairTerm> pair_terms_;
  std::vector<Eigen::Matrix<double, 7, 1>> phi_;  // φ_{r,b}: row r's 7 Φ_q entries on body b
  std::vector<Eigen::Matrix<double, 7, 1>> y_;    // M̂_b⁻¹ φ_{r,b} for every (body, row)
  std::vector<Mat4> Mpp_inv_;
  VecX g_hat_, rhs_, minv_g_, rhs_perm_, lambda_perm_;
};

}  // namespace gimbal
