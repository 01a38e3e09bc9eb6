#pragma once
// Initial assembly (docs/method.md §4.1, "Initial conditions"): Gauss-Newton with the
// minimum-norm correction brings the approximate initial positions onto Φ(q, 0) = 0, redundant
// rows are found by full pivoting and dropped, and the initial velocities are projected onto
// Φ_q q̇ = ν (minimum-norm change).
#include <vector>

#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"

namespace gimbal {

// The initial q and q̇ of the model as written: p normalized, ṗ = ½ Eᵀ ω (method.md §1.1).
void initial_coordinates(const Model& model, VecX* q, VecX* qd);

// Assembles *q and *qd in place at time t. Removes redundant rows from *system (listed in
// *redundant). Throws SimulationError(t) when the positions cannot be assembled.
void assemble_initial_state(MultibodySystem* system, double t, VecX* q, VecX* qd,
                            std::vector<RedundantConstraint>* redundant, AssemblyReport* report);

// Projects *q onto Φ(q, t) = 0 (minimum-norm Gauss-Newton, defined even where Φ_q loses rank)
// and *qd onto Φ_q q̇ = ν (smallest change). Used to step over a singular position, where the
// partitioned Newton iteration has no well-conditioned block. Returns false if it does not converge.
bool project_onto_constraints(MultibodySystem* system, double t, VecX* q, VecX* qd);

}  // namespace gimbal
