#pragma once
// The minimum-norm projection onto the constraints (docs/method.md §4.1 and
// §4.2), defined even where Φ_q loses rank.
#include <vector>

#include "solver/assemble/system.h"
#include "solver/linalg/permuted_pattern.h"
#include "solver/linalg/sparse_ldlt.h"

namespace gimbal {

// Projects q onto Φ(q, t) = 0 (minimum-norm Gauss-Newton, defined even where Φ_q loses rank) and
// q̇ onto Φ_q q̇ = ν (smallest change), for repeated use: the initial assembly, the singular-
// position bridge (where the partitioned Newton iteration has no well-conditioned block) and
// restarts. The pattern of Φ_qΦ_qᵀ, its fill-reducing order and symbolic analysis are made once per
// row set and its values filled in place, so a projection allocates nothing once the work vectors
// are sized.
class ConstraintProjector {
 public:
  // mu: the regularization of Φ_qΦ_qᵀ, relative to its largest diagonal entry. It bounds the
  // correction along a direction whose singular value is below √mu: 1e-10 where the projection
  // runs at singular positions (the bridge), smaller where a state only has to be assembled or
  // restored.
  explicit ConstraintProjector(double mu = 1e-10) : mu_(mu) {}
  struct PositionOptions {
    double max_step = 0;   // > 0: each step scaled so that no coordinate moves more (far-off guesses)
    double accept = 1e-13; // |Φ| accepted when 60 iterations have not reached 1e-13
  };
  struct PositionReport {
    int iterations = 0;
    double residual = 0;   // max |Φ| at the end
    int worst_row = 0;     // where it is
  };
  // Gauss-Newton Δq = −Φ_qᵀ(Φ_qΦ_qᵀ + μI)⁻¹Φ to |Φ| < 1e-13, p normalized between iterations.
  bool project_positions(MultibodySystem* system, double t, VecX* q, const VecX& qd,
                         const PositionOptions& options, PositionReport* report = nullptr);
  // q̇ ← q̇ − Φ_qᵀ(Φ_qΦ_qᵀ + μI)⁻¹(Φ_q q̇ − ν), twice (the second pass removes what μ left).
  bool project_velocities(MultibodySystem* system, double t, const VecX& q, VecX* qd);
  // Both, positions without damping (the state is near the constraints).
  bool project(MultibodySystem* system, double t, VecX* q, VecX* qd) {
    return project_positions(system, t, q, *qd, PositionOptions()) && project_velocities(system, t, *q, qd);
  }

 private:
  void setup_if_needed(MultibodySystem* system);
  void setup(const SpMat& J);
  bool factor(const SpMat& J);         // (Φ_qΦ_qᵀ + μI), values from J
  void min_norm_step(const SpMat& J, const VecX& b, VecX* dx);  // the smallest dx with J dx = b
  double mu_;
  int version_ = -1;
  SpMat A_;                             // upper triangle of P(JJᵀ + μI)Pᵀ (AMD order)
  PermutedSymmetricPattern pattern_;
  struct Pair {
    int a, b;  // value indices in J (same column)
    int slot;  // value slot in A_
  };
  std::vector<Pair> pairs_;
  std::vector<int> diag_slot_;
  SparseLdlt ldlt_;
  VecX rhs_, y_, step_, r_;
};

}  // namespace gimbal
