#include "solver/integrate/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/errors.h"
#include "common/run_format.h"
#include "solver/integrate/cvode_adapter.h"
#include "solver/integrate/integration.h"
#include "solver/integrate/repartition_monitor.h"
#include "solver/integrate/run_control.h"
#include "solver/integrate/singular_bridge.h"
#include "solver/solve/initial_assembly.h"

namespace gimbal {

std::vector<run_format::Column> output_column_info(const Model& model) {
  std::vector<run_format::Column> cols;
  for (const auto& o : model.outputs) {
    if (o.kind == "reaction") {
      for (int k = 0; k < 6; ++k)
        cols.push_back({model.joints[o.index].name + "." + run_format::kReactionSuffixes[k], run_format::kReactionUnits[k],
                        k < 3 ? "force" : "torque"});
    } else if (o.kind == "velocity") {
      for (int k = 0; k < 6; ++k)
        cols.push_back({model.bodies[o.index].name + "." + run_format::kVelocitySuffixes[k], run_format::kVelocityUnits[k],
                        k < 3 ? "velocity" : "angular velocity"});
    } else if (o.kind == "energy") {
      for (const char* c : run_format::kEnergyColumns) cols.push_back({c, run_format::kEnergyUnit, "energy"});
    } else if (o.kind == "measure") {
      cols.push_back({o.name, "", "measure"});
    }
  }
  cols.push_back({run_format::kConstraintErrorColumn, "", "constraint error"});
  return cols;
}

std::vector<std::string> output_columns(const Model& model) {
  std::vector<std::string> names;
  for (const auto& c : output_column_info(model)) names.push_back(c.name);
  return names;
}

std::string simulate_progress_line(double t, double t_end, long steps, double h, double elapsed_s) {
  char buf[200];
  int n = std::snprintf(buf, sizeof buf, "simulate: t = %.4f / %.4f s (%.0f%%)", t, t_end,
                        t_end > 0 ? 100.0 * t / t_end : 100.0);
  if (steps > 0) n += std::snprintf(buf + n, sizeof buf - n, ", %ld steps of %.2g s", steps, h);
  // the rate so far applied to what is left: a crawling integrator shows as a growing estimate
  if (t > 0 && t < t_end) std::snprintf(buf + n, sizeof buf - n, ", %.1f s left", elapsed_s * (t_end - t) / t);
  return buf;
}

namespace {

// Failed steps in a row that are retried from the last accepted state before the run fails: the
// first with a fresh partition there, the others by crossing on the full coordinates.
constexpr int kMaxRecoveries = 12;
// The absolute tolerance of a scene that gives none, relative to its relative tolerance.
constexpr double kDefaultAtolFactor = 1e-3;
// A frame time within this (relative to max(1, t)) past the end of a step is delivered with it.
constexpr double kFrameFuzz = 1e-12;

class Progress {
 public:
  explicit Progress(bool on, double end) : on_(on), end_(end), start_(std::chrono::steady_clock::now()) {}
  void update(double t, long steps, double h) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && t < end_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r  %s   ", simulate_progress_line(t, end_, steps, h, elapsed).c_str());
    std::fflush(stderr);
  }
  void done() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  double end_;
  std::chrono::steady_clock::time_point start_, last_{};
};

// One simulate() call: [P84] "Numerical integration", steps 1-13. Each part returns false when it
// stopped on request (SimulateOptions::stop) and throws SimulationError when the run fails.
class Run {
 public:
  Run(const Model& model, const SimulateOptions& options, FrameSink* sink)
      : wall_start_(std::chrono::steady_clock::now()),
        model_(model),
        t_end_(options.end_time >= 0 ? options.end_time : model.simulation.end_time),
        in_(model),
        frames_(model.simulation.frame_rate, t_end_, sink),
        limits_(options.max_steps, options.stop),
        progress_(options.progress, t_end_) {}

  SimulationResult execute() {
    try {
      if (start() && (in_.ny() == 0 ? kinematic() : integrate())) return finish(true, 0, "");
      result_.interrupted = true;
      char why[96];
      std::snprintf(why, sizeof why, "interrupted (stop requested) at t = %.6g s", t_);
      return finish(false, t_, why);
    } catch (const SimulationError& e) {
      return finish(false, e.time, e.what());
    }
  }

 private:
  bool start();
  bool kinematic();
  bool integrate();
  bool recover(int flag, double t_prev);
  bool frames_in_step();
  bool watch_partition();
  bool bridge(double exit_ratio);
  void restart(double t) {  // a new integration from the last converged point at t
    monitor_.restart();
    cv_->start(t);
  }
  SimulationResult finish(bool ok, double t, const std::string& why);

  const std::chrono::steady_clock::time_point wall_start_;
  const Model& model_;
  const double t_end_;
  SimulationResult result_;
  Integration in_;
  RepartitionMonitor monitor_;
  FrameClock frames_;
  RunLimits limits_;
  Progress progress_;
  std::optional<CvodeIntegrator> cv_;
  std::optional<SingularBridge> bridge_;
  std::vector<double> y0_;  // y at t = 0 (and the empty y of a fully driven system)
  double t_ = 0;            // the time reached
  int recoveries_ = 0;      // failed steps since the last accepted one
  std::string why_;
};

SimulationResult Run::finish(bool ok, double t, const std::string& why) {
  result_.ok = ok;
  result_.failed_at = ok ? 0 : t;
  result_.error = why;
  result_.frames = frames_.delivered();
  result_.constraint_rows = in_.system().num_rows();
  if (cv_) result_.steps = cv_->steps();
  if (bridge_) result_.bridges = bridge_->steps();
  result_.rhs_evaluations = in_.rhs_evaluations;
  result_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  progress_.done();
  return result_;
}

// [P84] steps 1-4: initial conditions, assembly, partition, and the first frame.
bool Run::start() {
  MultibodySystem& sys = in_.system();
  result_.coordinates = sys.num_coords();
  State s = sys.initial_state();
  assemble_initial_state(&sys, 0.0, &s.q, &s.qd, &result_.redundant, &result_.assembly);
  result_.constraint_rows = sys.num_rows();
  result_.dof = sys.num_coords() - sys.num_rows();
  sys.set_state(0.0, s.q, s.qd, VecX());
  sys.initialize_references();
  in_.set_consistent(0.0, s.q, s.qd, s.c);
  monitor_.repartition(&in_);
  y0_.assign(std::max(1, in_.ny()), 0.0);
  in_.pack(y0_.data());
  if (!in_.evaluate(0.0, y0_.data(), &why_)) throw SimulationError(0.0, why_);
  frames_.deliver(&in_);
  return !limits_.stop_requested();
}

// A fully driven system (0 degrees of freedom, no extra states): kinematic analysis at each frame
// time, no integration.
bool Run::kinematic() {
  while (frames_.pending()) {
    t_ = frames_.next_time();
    if (!in_.evaluate(t_, y0_.data(), &why_)) throw SimulationError(t_, why_);
    in_.system().accept_state();
    frames_.deliver(&in_);
    progress_.update(t_, 0, 0);
    if (limits_.stop_requested()) return false;
  }
  return true;
}

// [P84] steps 5-13 with CVODE: Adams predictor-corrector (functional iteration) or BDF.
bool Run::integrate() {
  const SimulationSettings& sim = model_.simulation;
  CvodeIntegrator::Settings settings;
  settings.bdf = sim.integrator == "bdf";
  settings.rtol = sim.tolerance;
  settings.atol = sim.abs_tolerance > 0 ? sim.abs_tolerance : kDefaultAtolFactor * sim.tolerance;
  settings.t_stop = t_end_;
  settings.max_step = sim.max_step;
  cv_.emplace(&in_, settings);
  bridge_.emplace(&in_, &monitor_, &frames_, &limits_, settings.rtol, settings.atol, t_end_);
  restart(0.0);
  while (t_ < t_end_ && frames_.pending()) {
    limits_.charge(cv_->steps() + bridge_->steps(), t_, t_end_);
    const double t_prev = t_;
    const int flag = cv_->step(&t_);
    if (flag < 0) {
      if (!recover(flag, t_prev)) return false;
      continue;
    }
    recoveries_ = 0;
    in_.snapshot_if_at(t_);
    in_.system().accept_state();
    if (!frames_in_step()) return false;
    progress_.update(t_, cv_->steps() + bridge_->steps(), cv_->last_step());
    if (limits_.stop_requested() || !watch_partition()) return false;
  }
  return true;
}

// After a failed step: restart from the last accepted state, first with a fresh partition there,
// then by crossing on the full coordinates (a singular position, where no partition works).
bool Run::recover(int flag, double t_prev) {
  // the time reached (the last accepted state); the message says when the load was seen
  if (!in_.fatal_error.empty()) throw SimulationError(t_prev, in_.fatal_error);
  if (recoveries_ < kMaxRecoveries && in_.has_accepted()) {
    const double t_a = in_.accepted_time();
    if (in_.restore_accepted()) {
      t_ = t_a;
      if (recoveries_++ == 0) {
        monitor_.repartition(&in_);
        ++result_.repartitions;
        restart(t_);
        return true;
      }
      return bridge(monitor_.exit_ratio(monitor_.candidate_ratio(&in_)));
    }
  }
  throw SimulationError(t_prev, "the integrator failed (" + CvodeIntegrator::flag_name(flag) + "): " + in_.last_error);
}

// The frames at exactly k / fps inside the step just taken, from CVODE's dense output; where the
// dependent block is ill conditioned there, or the dense output's state fails the evaluation's
// branch checks (a partitioned velocity solve that amplifies the interpolation error: a spinning
// wheel's e0 near 0), interpolated between the step's accepted ends instead (docs/method.md
// §4.4).
bool Run::frames_in_step() {
  while (frames_.pending() && frames_.next_time() <= t_ + kFrameFuzz * std::max(1.0, t_)) {
    const double tf = std::min(frames_.next_time(), t_);
    const double* y = cv_->interpolate(tf);
    if (!in_.evaluate(tf, y, &why_)) {
      if (!in_.fatal_error.empty() || !in_.frame_state_near_singular(tf, y)) throw SimulationError(tf, why_);
    } else if (monitor_.frame_ill_conditioned(in_.solver())) {
      in_.frame_state_near_singular(tf, y);
    }
    if (!frames_.capture(&in_).q.allFinite()) throw SimulationError(tf, "the state is not finite (NaN or Inf)");
    frames_.emit();
    if (limits_.stop_requested()) return false;
  }
  return true;
}

// The repartition monitor after an accepted step: repartition where the dependent block has
// deteriorated, and where no partition is well conditioned (the best is below the bridge fraction
// of the best ever seen) cross on the full coordinates instead: the partitioned velocity equation
// would amplify the integrator's error into energy errors and a jump between the branches.
bool Run::watch_partition() {
  if (!monitor_.after_step(in_.solver(), t_ < t_end_)) return true;
  if (!in_.evaluate(t_, cv_->y(), &why_)) return true;
  const bool changed = monitor_.repartition(&in_);
  if (monitor_.near_singular()) return bridge(monitor_.exit_ratio(monitor_.baseline_ratio()));
  if (changed) {
    ++result_.repartitions;
    restart(t_);
  }
  return true;
}

// Crosses a singular position from the last converged point (SingularBridge), writing the frames
// on the way, then repartitions and restarts the integrator there.
bool Run::bridge(double exit_ratio) {
  if (!bridge_->cross(exit_ratio, cv_->last_step(), cv_->steps(), &t_)) return false;
  monitor_.repartition(&in_);
  ++result_.repartitions;
  restart(t_);
  return true;
}

}  // namespace

SimulationResult simulate(const Model& model, const SimulateOptions& options, FrameSink* sink) {
  Run run(model, options, sink);
  return run.execute();
}

}  // namespace gimbal
