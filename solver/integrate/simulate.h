#pragma once
// The solver stage's entry point: assemble, partition, integrate, and hand each frame (exactly at
// t = k / frame_rate) to a FrameSink. [P84] "Numerical integration", steps 1-13.
#include <atomic>
#include <string>
#include <vector>

#include "common/math/types.h"
#include "common/run_format.h"
#include "solver/assemble/reaction.h"
#include "solver/solve/initial_assembly.h"
#include "solver/model/model.h"

namespace gimbal {

struct FrameData {
  double t = 0;
  VecX q, qd, qdd;             // [r; p] per body, 7 each
  VecX states;                 // extra ODE states c
  std::vector<Reaction> reactions;  // one per joint, in model.joints order
  double kinetic = 0, potential = 0;
  double constraint_error = 0; // max |Φ| over all rows (joints, drivers, normalization)
  std::vector<double> outputs; // the outputs.csv columns after t, in output_columns() order
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const FrameData& frame) = 0;
};

// Collects frames in memory (tests, benchmarks).
class FrameRecorder : public FrameSink {
 public:
  void on_frame(const FrameData& frame) override { frames.push_back(frame); }
  std::vector<FrameData> frames;
};

// The default step budget of a run: integrator and singular-position bridge steps together, over
// all the integrator's restarts. The longest shipped run, scenes/validation/iftomm_a01.yaml (2000 s
// at rtol 1e-12), takes 414,531 steps (2.8 s); the other scenes, tests and benchmarks at most
// 12,900 (the 128-link chain). A pendulum takes about 7 µs a step, a 128-link chain 0.2 ms.
inline constexpr long kDefaultMaxSteps = 1000000;

struct SimulateOptions {
  double end_time = -1;   // < 0: model.simulation.end_time
  bool progress = false;  // print simulated time to stderr
  long max_steps = kDefaultMaxSteps;  // the step budget (<= 0: none); a run that spends it fails
  // Checked after every accepted step and every frame: once it reads true, simulate() returns with
  // interrupted set and every frame computed so far delivered (a signal handler sets it).
  const std::atomic<bool>* stop = nullptr;
};

struct SimulationResult {
  bool ok = true;
  bool interrupted = false;  // stopped by SimulateOptions::stop (then ok is false and failed_at the time reached)
  std::string error;       // when !ok: what and why, naming elements and scene locations
  double failed_at = 0;    // when !ok: simulated time
  int frames = 0;
  int coordinates = 0, constraint_rows = 0, dof = 0;
  std::vector<RedundantConstraint> redundant;
  AssemblyReport assembly;
  long steps = 0, rhs_evaluations = 0, repartitions = 0;
  long bridges = 0;        // Taylor steps over singular positions (docs/method.md)
  double wall_time_s = 0;
};

// Names of the outputs.csv columns after t (the model's output requests, then constraint_error).
std::vector<std::string> output_columns(const Model& model);
// The same columns with their units and quantities (model.json "columns").
std::vector<run_format::Column> output_column_info(const Model& model);

// Never throws for a failure of the simulation itself: it returns ok = false with every frame up
// to the failure already delivered to sink. Throws InputError for a model that cannot be set up.
SimulationResult simulate(const Model& model, const SimulateOptions& options, FrameSink* sink);

// The progress line (SimulateOptions::progress), e.g.
//   simulate: t = 0.4000 / 12.0000 s (3%), 60848 steps of 2.1e-07 s, 1180.0 s left
// steps and the last step size h say when the integrator crawls (steps = 0: a kinematic run).
std::string simulate_progress_line(double t, double t_end, long steps, double h, double elapsed_s);

}  // namespace gimbal
