#pragma once
// The assembled equations of a Model ([P84] eqs. 13-30), as the solves and the integrator use
// them. It composes, each in its own file:
//   CoordinateLayout    where each body's coordinates sit in q        (model/coordinates.h)
//   RowLayout           rows of Φ, fixed patterns of Φ_q and K, labels (row_layout.h)
//   BodyKinematics      r, p, A, ṙ, ṗ (, a, ȧ) at the current state    (kinematics/)
//   JointMeasures       joint angles (unwrapped) and displacements      (kinematics/)
//   ConstraintEquations Φ, Φ_q, ν, γ and reactions from λ               (constraint_equations.h)
//   Inertia             M, gravity and quadratic-velocity forces        (inertia.h)
//   ForceSet            the force elements of the force-kind table     (forces/)
//   SystemMeasures      what expressions read                           (system_measures.h)
//   Outputs             the outputs.csv columns                         (outputs.h)
// The state is set from outside (set_state); everything else is derived from it and the Model.
#include <string>
#include <vector>

#include "common/math/types.h"
#include "solver/assemble/constraint_equations.h"
#include "solver/assemble/inertia.h"
#include "solver/assemble/outputs.h"
#include "solver/assemble/reaction.h"
#include "solver/assemble/row_layout.h"
#include "solver/assemble/system_measures.h"
#include "solver/expr/expression.h"
#include "solver/forces/force_set.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/kinematics/joint_measures.h"
#include "solver/model/coordinates.h"
#include "solver/model/model.h"
#include "solver/model/state.h"

namespace gimbal {

class MultibodySystem : public MeasureProvider {
 public:
  explicit MultibodySystem(const Model& model);
  MultibodySystem(const MultibodySystem&) = delete;
  MultibodySystem& operator=(const MultibodySystem&) = delete;

  const Model& model() const { return model_; }
  const CoordinateLayout& coordinates() const { return coords_; }
  const RowLayout& rows() const { return rows_; }
  int num_coords() const { return coords_.num_coords(); }
  int num_rows() const { return rows_.num_rows(); }  // active constraint rows
  // Extra ODE states: the scene's `states`, then the force elements' own.
  int num_states() const { return static_cast<int>(model_.states.size()) + forces_.num_states(); }
  int num_full_rows() const { return rows_.num_full_rows(); }
  int pattern_version() const { return rows_.pattern_version(); }

  std::string row_label(int r) const { return rows_.row_label(r); }
  std::string row_equation(int r) const { return rows_.row_equation(r); }
  int row_joint(int r) const { return rows_.row_joint(r); }
  int full_row(int r) const { return rows_.full_row(r); }
  // Drops the given active rows (redundant constraints) and rebuilds the patterns.
  void deactivate_rows(std::vector<int> rows);

  // The model's initial state as written (before assembly): p normalized, ṗ = ½ Eᵀ ω
  // (method.md §1.1), extra states at their initial values.
  State initial_state() const;

  // Sets the state every later evaluation reads. c may be empty (kept as it was).
  void set_state(double t, const VecX& q, const VecX& qd, const VecX& c);
  void set_state(const State& s) { set_state(s.t, s.q, s.qd, s.c); }
  // The same with q and t unchanged since the last set_state: velocities and states only (the
  // rotation matrices are kept).
  void set_velocities(const VecX& qd, const VecX& c);
  double time() const { return t_; }

  // Φ at the current state; with jacobian also the Φ_q values and ν; with velocity_terms also
  // ν and γ (Φ_q values are then kept from the last evaluation unless jacobian is set too).
  void evaluate_constraints(bool jacobian, bool velocity_terms);
  const VecX& Phi() const { return constraints_.Phi(); }
  const SpMat& Phi_q() const { return constraints_.Phi_q(); }
  const VecX& nu() const { return constraints_.nu(); }
  const VecX& gamma() const { return constraints_.gamma(); }

  // Generalized forces g (applied + gravity + quadratic-velocity terms of [P84] eq. 17).
  void evaluate_forces(VecX* g);
  // Extra-state rates ċ ([P84] eq. 24): the scene's rate expressions, then the elements' own.
  void evaluate_state_rates(VecX* c_dot);

  // The augmented matrix [M Φ_qᵀ; Φ_q 0] ([P84] eqs. 20, 30) with its pattern fixed; values are
  // refilled from the current state by fill_augmented() after evaluate_constraints(true, ·).
  const SpMat& augmented() const { return K_; }
  void fill_augmented();

  // Per-joint reactions on body2 from λ (active rows), docs/method.md §5.
  void reactions(const VecX& lambda, std::vector<Reaction>* out) const {
    constraints_.reactions(lambda, bodies_, out);
  }
  double kinetic_energy() const { return inertia_.kinetic_energy(bodies_); }
  double potential_energy() const;

  // Call once after assembly: angle references, screw offsets, default free lengths and angles.
  void initialize_references();
  // Call at accepted points: advances the angle unwrapping and the elements' accepted state.
  void accept_state();

  // Lagrange multipliers of the last acceleration solve, read by reaction measures.
  void set_last_lambda(const VecX& lambda) { measures_.set_last_lambda(lambda); }
  // Accelerations of the last acceleration solve, read by the flexible bodies' geometric stiffening
  // and by point accelerations (pax(body, point), ...).
  void set_last_accelerations(const VecX& qdd) {
    inertia_.set_last_accelerations(bodies_, qdd);
    measures_.set_last_accelerations(qdd);
  }

  double measure(MeasureKind kind, int index) const override { return measures_.measure(kind, index); }
  double measure_of(const MeasureRef& m) const override { return measures_.measure_of(m); }
  // After evaluate_forces: the element whose loads were not finite there, or -1 (docs/method.md §9).
  // Checked once per evaluation on g; the element is found only when g is not finite.
  int nonfinite_force_element() const { return nonfinite_element_; }
  // The output columns of one frame (output_columns() order) at the current state.
  void evaluate_outputs(const std::vector<Reaction>& reactions, std::vector<double>* out);

  const BodyKin& kin(int body) const { return bodies_[body]; }
  const BodyKinematics& bodies() const { return bodies_; }

 private:
  ForceEnv force_env() const { return ForceEnv{model_, bodies_, joints_, &ctx_, c_.data()}; }

  const Model& model_;
  CoordinateLayout coords_;
  RowLayout rows_;
  double t_ = 0;
  VecX q_, qd_, c_;
  BodyKinematics bodies_;
  JointMeasures joints_;
  mutable ExprContext ctx_;  // what every compiled expression of the system reads
  ConstraintEquations constraints_;
  Inertia inertia_;
  ForceSet forces_;
  ForceEnv env_;             // the elements' view of the state, for the measures
  SystemMeasures measures_;
  Outputs outputs_;
  std::vector<CompiledExpr> state_rate_expr_;
  SpMat K_;
  int nonfinite_element_ = -1;
};

}  // namespace gimbal
