#pragma once
// The bridge over a singular position (docs/method.md §4.2). Where no partition of the
// coordinates is well conditioned (the repartition monitor's verdict), the partitioned velocity
// equation u̇ = Φ_u⁻¹(ν − Φ_v v̇) amplifies the integrator's error without bound: into energy
// errors, and into a jump between the branches that cross there. The run then steps on the full
// coordinates y = (q, q̇, c) with an embedded Dormand–Prince 5(4) pair and the accelerations of the
// regularized Schur matrix (defined where Φ_q loses rank), each accepted step projected onto the
// constraints, until a partition is well conditioned again; the caller then repartitions and
// restarts the integrator there.
#include "solver/integrate/integration.h"
#include "solver/integrate/repartition_monitor.h"
#include "solver/integrate/run_control.h"
#include "solver/solve/projector.h"

namespace gimbal {

class SingularBridge {
 public:
  // The bridge's steps are held to this fraction of the integrator's tolerances: their local
  // errors go into the full coordinates, and so the energy, directly.
  static constexpr double kTolerance = 0.3;
  // Consecutive rejected steps after which the crossing fails.
  static constexpr int kMaxRejected = 50;

  // rtol, atol: the integrator's tolerances; t_end: the end of the run.
  SingularBridge(Integration* in, RepartitionMonitor* monitor, FrameClock* frames, const RunLimits* limits,
                 double rtol, double atol, double t_end)
      : in_(in), monitor_(monitor), frames_(frames), limits_(limits), rtol_(kTolerance * rtol),
        atol_(kTolerance * atol), t_end_(t_end) {}

  // Crosses from the last converged point until the best partition's condition there exceeds
  // exit_ratio (or to t_end), delivering the frames on the way; *t is the time reached. h_last is
  // the integrator's last step (its first guess), integrator_steps the integrator's steps so far
  // in the run (for the step budget). False when stopped on request; throws SimulationError when
  // no step can be taken or the step budget is spent.
  bool cross(double exit_ratio, double h_last, long integrator_steps, double* t);
  // Bridge steps taken over the run.
  long steps() const { return steps_; }

 private:
  // One Dormand–Prince 5(4) step of length h from the last converged point. *err is the weighted
  // RMS norm of the embedded error estimate (rtol·|y| + atol, as CVODE's). When it is at most 1
  // the step is taken: q and q̇ are projected onto the constraints (minimum-norm, which keeps the
  // momentum along the physical branch) and the result becomes the last converged point. False
  // when a stage fails.
  bool rk_step(double h, double* err);
  // ẏ at the stage point y, at time t, into *k; false when the accelerations fail or are not finite.
  bool derivative_at(double t, const VecX& y, VecX* k);

  Integration* in_;
  RepartitionMonitor* monitor_;
  FrameClock* frames_;
  const RunLimits* limits_;
  double rtol_, atol_, t_end_;
  long steps_ = 0;
  ConstraintProjector projector_;  // μ = 1e-10: it runs at singular positions
  VecX y0_, y_, k_[7], q_, qd_, qdd_, c_, lambda_, c_dot_;  // step scratch, sized once
};

}  // namespace gimbal
