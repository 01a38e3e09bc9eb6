#pragma once
// Initial assembly (docs/method.md §4.1): Gauss-Newton with the minimum-norm
// correction brings the approximate initial positions onto Φ(q, 0) = 0, redundant rows are found
// by full pivoting and dropped, and the initial velocities are projected onto Φ_q q̇ = ν
// (minimum-norm change).
#include <string>
#include <utility>
#include <vector>

#include "solver/assemble/system.h"

namespace gimbal {

struct RedundantConstraint {
  std::string joint;     // joint name
  std::string equation;  // e.g. "dot1(g_i, h_j)"
  int row = 0;           // row in Φ
};

struct AssemblyReport {
  int iterations = 0;
  double max_body_move = 0;  // largest CM displacement (m)
  std::vector<std::pair<std::string, double>> moved;  // bodies moved by > 1e-9 m
};

// The initial q and q̇ of the model as written: p normalized, ṗ = ½ Eᵀ ω (method.md §1.1).
void initial_coordinates(const Model& model, VecX* q, VecX* qd);

// Assembles *q and *qd in place at time t. Removes redundant rows from *system (listed in
// *redundant). Throws SimulationError(t) when the positions cannot be assembled.
void assemble_initial_state(MultibodySystem* system, double t, VecX* q, VecX* qd,
                            std::vector<RedundantConstraint>* redundant, AssemblyReport* report);

}  // namespace gimbal
