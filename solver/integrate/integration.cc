#include "solver/integrate/integration.h"

#include <algorithm>
#include <cmath>

namespace gimbal {

Integration::Integration(const Model& model) : sys_(model), solver_(&sys_) {
  // Newton's stop |Φ| ≤ 1e-4 rtol, within [1e-13, 1e-8]: four orders below what the integrator
  // controls (1e-13 was set for the IFToMM pendulum at rtol 1e-12). The cap was 1e-10; at
  // 1e-8 the 128-link chain at rtol 1e-4 takes 7 % fewer evaluations and 12 % less time, at
  // the same energy error (geometric mean over bench/solver/equal_accuracy.sh's ensemble).
  // Simbody's default constraint tolerance is its accuracy itself.
  solver_.position_tolerance = std::clamp(1e-4 * model.simulation.tolerance, 1e-13, 1e-8);
  // The extra correction after convergence takes Φ to rounding, so that the derivative is a
  // function of y alone: needed only where the floor holds the stop above 1e-4 rtol (rtol <
  // 1e-9), where the integrator could notice it. Elsewhere it cost 3.6 % of the instructions.
  solver_.polish = solver_.position_tolerance > 1.01e-4 * model.simulation.tolerance;
}

void Integration::set_consistent(double t, const VecX& q, const VecX& qd, const VecX& c) {
  t_last_ = t;
  q_ = q;
  qd_ = qd;
  c_ = c;
  if (qdd_.size() != q.size()) qdd_ = VecX::Zero(q.size());
}

void Integration::pack(double* y) const {
  const auto& v = solver_.partition().independent;
  for (int a = 0; a < k(); ++a) {
    y[a] = q_[v[a]];
    y[k() + a] = qd_[v[a]];
  }
  for (int s = 0; s < sys_.num_states(); ++s) y[2 * k() + s] = c_[s];
}

bool Integration::evaluate(double t, const double* y, std::string* why) {
  const auto& v = solver_.partition().independent;
  // Second-order Taylor predictor for the dependent coordinates. (It once made the 64-link
  // chain lose 180 J at t = 3.61 s by changing the rounding: that was a decayed pivot the
  // repartition monitor did not see, fixed by PartitionedSolver::pivot_ratio().)
  const double dt = t - t_last_;
  q_work_ = q_ + dt * qd_ + (0.5 * dt * dt) * qdd_;
  qd_work_ = qd_;
  for (int a = 0; a < k(); ++a) {
    q_work_[v[a]] = y[a];
    qd_work_[v[a]] = y[k() + a];
  }
  c_work_.resize(sys_.num_states());
  for (int s = 0; s < sys_.num_states(); ++s) c_work_[s] = y[2 * k() + s];
  q_pred_ = q_work_;
  if (!solver_.solve_positions(t, &q_work_, qd_work_, why)) return false;
  // Root check: Newton's correction of a predictor that is O(dt² q̈) off must stay small; a
  // correction of the size of the coordinates themselves means it converged to another solution
  // (another assembly mode of the mechanism). Refuse it: the integrator retries a smaller step.
  if (dt != 0 && q_.size() == q_work_.size()) {
    const double moved = (q_work_ - q_pred_).cwiseAbs().maxCoeff();
    const double bound = 0.5 * std::abs(dt) * qd_.cwiseAbs().maxCoeff() + 2.0 * dt * dt * qdd_.cwiseAbs().maxCoeff() + 1e-7;
    if (moved > bound) {
      if (why) *why = "Newton-Raphson converged to another solution branch (correction " + std::to_string(moved) + ")";
      return false;
    }
  }
  if (!solver_.solve_velocities(t, q_work_, &qd_work_)) {
    if (why) *why = "the velocity equation Φ_u u̇ = ν − Φ_v v̇ is singular";
    return false;
  }
  // Branch check: the two branches that cross at a singular position (or at a turning point
  // of the independent coordinates) have different tangents, so a Newton solve that landed on
  // the other one shows as a jump of the velocities away from their prediction. Refuse it: the
  // integrator retries with a smaller step, where the predictor picks the physical branch.
  if (dt != 0 && qd_.size() == qd_work_.size()) {
    const double jump = (qd_work_ - (qd_ + dt * qdd_)).cwiseAbs().maxCoeff();
    const double scale = qd_.cwiseAbs().maxCoeff() + std::abs(dt) * qdd_.cwiseAbs().maxCoeff();
    if (jump > 0.25 * scale + 1e-8) {
      if (why) *why = "the dependent coordinates jumped to another solution branch (velocity jump " +
                      std::to_string(jump) + ")";
      return false;
    }
  }
  const bool solved =
      solver_.solve_accelerations(t, q_work_, qd_work_, c_work_, &qdd_, &lambda_, /*jacobian_current=*/true);
  if (element_failed(t, why)) return false;
  if (!solved) {
    if (why) *why = "the augmented system [M Φ_qᵀ; Φ_q 0] is singular (a redundant or degenerate constraint)";
    return false;
  }
  sys_.set_last_lambda(lambda_);
  sys_.set_last_accelerations(qdd_);
  t_last_ = t;
  q_.swap(q_work_);
  qd_.swap(qd_work_);
  c_ = c_work_;
  return true;
}

// A force element whose loads are not finite at a finite state ends the run (docs/method.md §9):
// no smaller step cures it, so the failure is marked fatal for the caller.
bool Integration::element_failed(double t, std::string* why) {
  const int e = sys_.nonfinite_force_element();
  if (e < 0) return false;
  fatal_error = "force element '" + sys_.model().forces[static_cast<size_t>(e)].name + "' (" +
                sys_.model().forces[static_cast<size_t>(e)].loc.str() + ") gave a non-finite load (NaN or Inf) at t = " +
                std::to_string(t) + " s";
  if (why) *why = fatal_error;
  return true;
}

void Integration::derivative(double* ydot) {
  const auto& v = solver_.partition().independent;
  for (int a = 0; a < k(); ++a) {
    ydot[a] = qd_[v[a]];
    ydot[k() + a] = qdd_[v[a]];
  }
  if (sys_.num_states() > 0) {
    sys_.evaluate_state_rates(&c_dot_);
    for (int s = 0; s < sys_.num_states(); ++s) ydot[2 * k() + s] = c_dot_[s];
  }
}

void Integration::frame(FrameData* f) {
  f->t = t_last_;
  f->q = q_;
  f->qd = qd_;
  f->qdd = qdd_;
  f->states = c_;
  sys_.reactions(lambda_, &f->reactions);
  f->kinetic = sys_.kinetic_energy();
  f->potential = sys_.potential_energy();
  sys_.evaluate_outputs(f->reactions, &f->outputs);
  f->constraint_error = f->outputs.back();
}

bool Integration::accelerations_at(double t, const VecX& q, const VecX& qd, const VecX& c) {
  const bool solved = solver_.solve_accelerations_regularized(t, q, qd, c, &qdd_, &lambda_);
  if (element_failed(t, &last_error) || !solved) return false;
  sys_.set_last_lambda(lambda_);
  sys_.set_last_accelerations(qdd_);
  t_last_ = t;
  q_ = q;
  qd_ = qd;
  c_ = c;
  return true;
}

void Integration::snapshot_if_at(double t) {
  if (t_last_ != t) return;
  if (has_accepted_) {  // the accepted point before it, for frames inside the last step
    prev_t_ = acc_t_;
    prev_q_.swap(acc_q_);
    prev_qd_.swap(acc_qd_);
    prev_qdd_.swap(acc_qdd_);
    has_prev_ = true;
  }
  acc_t_ = t_last_;
  acc_q_ = q_;
  acc_qd_ = qd_;
  acc_qdd_ = qdd_;
  acc_c_ = c_;
  has_accepted_ = true;
}

bool Integration::restore_accepted() {
  if (!has_accepted_) return false;
  VecX q = acc_q_, qd = acc_qd_;
  if (!restore_projector_.project(&sys_, acc_t_, &q, &qd)) return false;
  set_consistent(acc_t_, q, qd, acc_c_);
  qdd_ = acc_qdd_;
  return true;
}

bool Integration::frame_state_near_singular(double t, const double* y) {
  if (!has_prev_ || !(prev_t_ < t && t <= acc_t_)) return false;
  const double h = acc_t_ - prev_t_, s = (t - prev_t_) / h;
  const double h00 = (2 * s - 3) * s * s + 1, h10 = ((s - 2) * s + 1) * s, h01 = (3 - 2 * s) * s * s,
               h11 = (s - 1) * s * s;
  VecX& q = q_work_;  // the work vectors, sized by evaluate(): no allocation per frame
  VecX& qd = qd_work_;
  q = h00 * prev_q_ + (h10 * h) * prev_qd_ + h01 * acc_q_ + (h11 * h) * acc_qd_;
  qd = h00 * prev_qd_ + (h10 * h) * prev_qdd_ + h01 * acc_qd_ + (h11 * h) * acc_qdd_;
  const CoordinateLayout& coords = sys_.coordinates();
  for (int b = 0; b < coords.num_bodies(); ++b) q.segment<4>(coords.body(b).p()).normalize();
  c_work_.resize(sys_.num_states());
  for (int i = 0; i < sys_.num_states(); ++i) c_work_[i] = y[2 * k() + i];
  if (!projector_.project(&sys_, t, &q, &qd)) return false;
  return accelerations_at(t, q, qd, c_work_);
}

}  // namespace gimbal
