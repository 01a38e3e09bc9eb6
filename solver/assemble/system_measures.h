#pragma once
// The system measures expressions read (x(body), angle(joint), fx(joint), length(spring),
// state(name), px(body, point, frame), element quantities q(element), ..., docs/scene_format.md)
// at the current state. A flexible body's point is its deformed place (docs/method.md §7.5). Reactions and point accelerations are those of the last acceleration
// solve (its multipliers and q̈): lagged by one evaluation inside a step (docs/method.md §6.3),
// and reactions are computed once per solve however many measures read them.
#include <memory>
#include <vector>

#include "solver/assemble/constraint_equations.h"
#include "solver/expr/expression.h"
#include "solver/forces/force_set.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/kinematics/joint_measures.h"
#include "solver/model/coordinates.h"

namespace gimbal {

struct AttachmentModes;  // solver/model/attachment.h
struct PointMotion;      // solver/kinematics/point_kinematics.h

class SystemMeasures : public MeasureProvider {
 public:
  SystemMeasures(const Model& model, const CoordinateLayout& layout, const BodyKinematics& bodies,
                 const JointMeasures& joints, const ConstraintEquations& constraints, const ForceSet& forces,
                 const ForceEnv& env, const VecX& c);

  double measure(MeasureKind kind, int index) const override;
  double measure_of(const MeasureRef& m) const override;

  // q̈ of the last acceleration solve, read by the point accelerations (zero until the first).
  void set_last_accelerations(const VecX& qdd) { qdd_last_ = qdd; }

  // Multipliers of the last acceleration solve (active rows).
  void set_last_lambda(const VecX& lambda) {
    lambda_last_ = lambda;
    reactions_valid_ = false;
  }
  void reset(int num_rows) { set_last_lambda(VecX::Zero(num_rows)); }

 private:
  double point_measure(const MeasureRef& m) const;
  PointMotion point_of(int body, int point) const;

  const Model& model_;
  const CoordinateLayout& layout_;
  const BodyKinematics& bodies_;
  const JointMeasures& joints_;
  const ConstraintEquations& constraints_;
  const ForceSet& forces_;
  const ForceEnv& env_;
  const VecX& c_;
  VecX lambda_last_, qdd_last_;
  // Per body and named point: the point's modes Φ (∂s̄/∂a) on a flexible body, null on a rigid one.
  std::vector<std::vector<std::shared_ptr<const AttachmentModes>>> point_modes_;
  mutable std::vector<Reaction> reactions_;
  mutable bool reactions_valid_ = false;
};

}  // namespace gimbal
