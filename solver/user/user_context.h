#pragma once
// What a user element reads and does at run time (gimbal_user.h user::Context, user::Loads), over
// the force elements' view of the state (ForceEnv: body kinematics, joint measures, the
// expression context) and the ForceAccumulator, so user loads reach any body through the same
// path as built-in ones. Made on the stack at each call; never allocates.
#include <string>
#include <vector>

#include "solver/expr/expression.h"
#include "solver/forces/force_element.h"
#include "solver/user/gimbal_user.h"

namespace gimbal {

class UserContext final : public user::Context {
 public:
  // exprs: the element's expressions by handle (parameters, then compile()'s); states: its own.
  UserContext(const ForceEnv& env, const std::vector<CompiledExpr>& exprs, const double* states, int num_states)
      : env_(env), exprs_(exprs), states_(states), num_states_(num_states) {}

  double time() const override { return env_.ctx->t; }
  user::Vec3 gravity() const override;
  user::BodyState body(user::Body b) const override;
  user::PointState point(user::Point p) const override;
  user::JointState joint(user::Joint j) const override;
  double value(user::Expression e) const override;
  double table(user::Table t, double x) const override;
  double table(user::Table t, double x, double y) const override;
  int num_states() const override { return num_states_; }
  double state(int k) const override;

 private:
  bool valid_body(int b) const { return b >= -1 && b < env_.bodies.num_bodies(); }

  const ForceEnv& env_;
  const std::vector<CompiledExpr>& exprs_;
  const double* states_;
  int num_states_;
};

class UserLoads final : public user::Loads {
 public:
  UserLoads(const ForceEnv& env, ForceAccumulator* acc) : env_(env), acc_(*acc) {}
  // Q_r = F, Q_p = 2 Gᵀ s̃' Aᵀ F (method.md §1.4), through ForceAccumulator.
  void force(user::Point at, user::Vec3 F) override;
  void couple(user::Body on, user::Vec3 n) override;  // Q_p = 2 Eᵀ n

  // The first non-finite load the element applied (not applied), or "" (the run then fails).
  const std::string& non_finite() const { return non_finite_; }

 private:
  bool finite(const user::Vec3& v, const char* what, int body);

  const ForceEnv& env_;
  ForceAccumulator& acc_;
  std::string non_finite_;  // built only on failure
};

}  // namespace gimbal
