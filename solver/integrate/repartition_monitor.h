#pragma once
// The repartition monitor (docs/method.md §4.1 (b), §4.4): it chooses the partition of the
// coordinates at the last converged point, watches the conditioning of the dependent block Φ_u
// after every accepted step, and decides when to repartition and when a singular position, where
// no partition is well conditioned, must be crossed on the full coordinates (singular_bridge.h).
#include "solver/integrate/integration.h"
#include "solver/solve/partition.h"

namespace gimbal {

// When the monitor refreshes its condition estimate. An estimate costs two to five solves, and
// between steps it changes slowly: it is refreshed before its measured decay per step could take
// it to the nearest threshold below (half the log margin over the decay rate), at most 4 steps
// apart, and at once when the pivot ratio moves by 30 %. (Refreshed at every step within 0.6 of
// the baseline, the 128-link chain, whose estimate sits at about half its baseline for the whole
// run, spent 9 % of its instructions on it.)
class EstimateSchedule {
 public:
  void reset() {  // a new partition or state: estimate afresh at the next step
    estimate_ = 0;
    pivot_ = 0;
  }
  // The last estimate (0 after reset()).
  double estimate() const { return estimate_; }
  // After an accepted step: refreshes the estimate when due. `pivot` is the solver's pivot ratio
  // now, `threshold` the nearest threshold below that the estimate is watched for.
  void after_step(const PartitionedSolver& solver, double pivot, double threshold);

 private:
  static constexpr int kMaxInterval = 4;  // steps between two estimates at most
  double estimate_ = 0, pivot_ = 0;       // the last estimate, and the pivot ratio when it was made
  int steps_since_ = 0, interval_ = 1;
};

class RepartitionMonitor {
 public:
  // Repartition when the dependent block's reciprocal condition estimate fell to this fraction of
  // its value at partition time (docs/method.md §4.1 (b)).
  static constexpr double kConditionDecay = 0.3;
  // ... or when its pivot ratio fell to this fraction of its best since then (see baseline_pivot()).
  static constexpr double kPivotDecay = 0.1;
  // Bridge a singular position when even the best partition has fallen to this fraction of the
  // best conditioning seen. With the full-coordinate bridge, 0.1 keeps the parallelogram's energy
  // error at rtol = atol = 1e-9 within 1.6e-7 … 5.1e-7 relative over crank speeds 0.8 … 1.5 rad/s
  // (1e-6 … 4e-5 at 1e-2, where the partitioned steps next to the flat positions amplify the
  // integrator's error).
  static constexpr double kBridgeFraction = 0.1;
  // A frame inside a partitioned step is interpolated between the step's end points when the
  // condition there is below this fraction of the best (docs/method.md §4.4).
  static constexpr double kSingularFrameFraction = 1e-2;
  // Pivots below this fraction of the largest are rank-deficient in partition_coordinates().
  static constexpr double kRankTolerance = 1e-12;

  // Full-pivot repartition at the last converged point of *in; true when the partition changed.
  // A new partition is kept only when its dependent block is clearly better conditioned than the
  // old one there. Throws SimulationError when Φ_q has no square block at all.
  bool repartition(Integration* in);
  // Reciprocal condition of the best partition at the last converged point (no change made).
  double candidate_ratio(Integration* in);

  // A new partition or integrator: the condition is estimated afresh at the next step.
  void restart() { schedule_.reset(); }
  // After an accepted step before t_end: true when the dependent block has deteriorated (condition
  // or pivot decay, or near a singular position), so that the caller repartitions.
  bool after_step(const PartitionedSolver& solver, bool before_end);
  // After a repartition: no partition is well conditioned here, a singular position to bridge.
  bool near_singular() const { return baseline_ratio_ < kBridgeFraction * best_ratio_; }
  // The candidate condition at which a bridge that started at `entry` ends: kExitGain times better
  // conditioned than at entry, between kExitLow and kExitHigh times the bridge threshold (above
  // it, so that the next step does not bridge again).
  double exit_ratio(double entry) const;
  static constexpr double kExitGain = 10.0, kExitLow = 1.5, kExitHigh = 3.0;
  // A frame in the last partitioned step whose dependent block is ill conditioned there (checked
  // only where the last step's estimate is within kFrameCheckMargin of that: 1.6 % of the 64-link
  // chain's instructions went to a fresh estimate at every frame).
  bool frame_ill_conditioned(const PartitionedSolver& solver) const;
  static constexpr double kFrameCheckMargin = 20;

  double baseline_ratio() const { return baseline_ratio_; }
  // The best conditioning any partition had so far: the reference for "near a singular position".
  double best_ratio() const { return best_ratio_; }

 private:
  // The pivot ratio's reference is the best it has been since the partition was chosen, not its
  // value then: a partition kept at a poor moment (a rejected repartition) set it so low that a
  // later decay of one Euler parameter went unseen (the 8-link chain at 1e-9 lost 3.6e-4 J). The
  // monitor acts on a fall to kPivotDecay of it (kConditionDecay repartitioned the IFToMM pendulum
  // on its ordinary swing, and its energy error grew from 4e-8 to 2e-7 J).
  double baseline_pivot(const PartitionedSolver& solver);
  void keep_baselines(const PartitionedSolver& solver);

  EstimateSchedule schedule_;
  double baseline_ratio_ = 1;
  double baseline_pivot_ = 1;
  double best_ratio_ = 0;
};

}  // namespace gimbal
