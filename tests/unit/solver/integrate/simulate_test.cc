// The run contract of simulate() (solver/integrate/simulate.h): a stop request ends the run after
// the frame or step at which it came, with every frame so far delivered and the same as in an
// uninterrupted run; the step budget counts integrator and singular-position bridge steps over the
// whole run (all the integrator's restarts); a failing SUNDIALS call gives a failed result naming
// the call and its flag.
#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

Model load(const std::string& scene) {
  std::ifstream f(test::scenes_dir() / scene);
  std::stringstream ss;
  ss << f.rdbuf();
  return load_scene_from_string(ss.str(), scene);
}

// Records the frames and raises the stop flag once frame `stop_after` has been delivered.
class StoppingSink : public FrameSink {
 public:
  StoppingSink(std::atomic<bool>* stop, int stop_after) : stop_(stop), stop_after_(stop_after) {}
  void on_frame(const FrameData& frame) override {
    frames.push_back(frame);
    if (static_cast<int>(frames.size()) == stop_after_ + 1) stop_->store(true);
  }
  std::vector<FrameData> frames;

 private:
  std::atomic<bool>* stop_;
  int stop_after_;
};

// The frames of a shorter run are those of the full run, bit for bit (the same computation).
void expect_same_frames(const std::vector<FrameData>& part, const std::vector<FrameData>& full) {
  ASSERT_LE(part.size(), full.size());
  for (size_t i = 0; i < part.size(); ++i) {
    EXPECT_EQ(part[i].t, full[i].t) << "frame " << i;
    EXPECT_EQ(part[i].q, full[i].q) << "frame " << i;
    EXPECT_EQ(part[i].qd, full[i].qd) << "frame " << i;
  }
}

// The parallelogram four-bar (scenes/parallelogram.yaml, 10 s at rtol 1e-9) passes its flat,
// singular positions 10 times: bridge steps, repartitions and integrator restarts. Stopped after
// frame k, the run has delivered exactly frames 0 … k, those of the full run, and says it was
// interrupted. Frames 79, 152, 195, 210, 252, 253 and 268 are delivered from inside a bridge
// (measured on this solver; the others from CVODE's dense output).
TEST(Simulate, StopAfterFrameKDeliversExactlyFramesUpToK) {
  const Model m = load("parallelogram.yaml");
  FrameRecorder full;
  const SimulationResult whole = simulate(m, {}, &full);
  ASSERT_TRUE(whole.ok) << whole.error;
  ASSERT_EQ(full.frames.size(), 301u);
  ASSERT_GT(whole.bridges, 0);
  EXPECT_FALSE(whole.interrupted);
  for (const int k : {0, 1, 40, 79, 120, 152, 195, 210, 252, 253, 268, 299}) {
    std::atomic<bool> stop{false};
    StoppingSink sink(&stop, k);
    SimulateOptions options;
    options.stop = &stop;
    const SimulationResult r = simulate(m, options, &sink);
    EXPECT_TRUE(r.interrupted) << "k = " << k;
    EXPECT_FALSE(r.ok) << "k = " << k;
    EXPECT_EQ(r.frames, k + 1);
    ASSERT_EQ(sink.frames.size(), static_cast<size_t>(k + 1));
    expect_same_frames(sink.frames, full.frames);
    EXPECT_GE(r.failed_at, sink.frames.back().t) << "the time reached";
    EXPECT_THAT(r.error, ::testing::HasSubstr("interrupted"));
  }
}

// A fully driven system (no degrees of freedom) takes no steps: it is stopped after a frame too.
TEST(Simulate, StopInAKinematicRun) {
  const Model m = load_scene_from_string(R"(format: gimbal-scene/1
name: driven-crank
bodies:
  - {name: crank, mass: 1, inertia: [0.01, 0.08, 0.08], position: [0.5, 0, 0]}
joints:
  - {name: pivot, type: revolute, body1: ground, body2: crank, at: [0, 0, 0], axis: [0, 0, 1], drive: "t"}
simulation: {end_time: 1, frame_rate: 30}
)", "driven.yaml");
  std::atomic<bool> stop{false};
  StoppingSink sink(&stop, 4);
  SimulateOptions options;
  options.stop = &stop;
  const SimulationResult r = simulate(m, options, &sink);
  EXPECT_EQ(r.dof, 0);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(sink.frames.size(), 5u);
  EXPECT_DOUBLE_EQ(sink.frames.back().t, 4.0 / 30);
  EXPECT_EQ(r.steps, 0);
}

// A stop requested before the run: the first frame (t = 0) is delivered, nothing more.
TEST(Simulate, StopBeforeTheRunDeliversTheFirstFrame) {
  const Model m = load("pendulum.yaml");
  std::atomic<bool> stop{true};
  FrameRecorder rec;
  SimulateOptions options;
  options.stop = &stop;
  const SimulationResult r = simulate(m, options, &rec);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(rec.frames.size(), 1u);
  EXPECT_EQ(rec.frames[0].t, 0.0);
  EXPECT_EQ(r.steps, 0);
}

// The budget is the sum of CVODE's steps over all its restarts and the bridge steps. The
// parallelogram's run takes N of them: with max_steps = N it completes as without a limit, with
// N − 1 it fails, having taken exactly N − 1, saying the limit and the time reached, with the
// frames up to that time those of the full run.
TEST(Simulate, StepBudgetCountsRestartsAndBridgeSteps) {
  const Model m = load("parallelogram.yaml");
  FrameRecorder full;
  SimulateOptions unlimited;
  unlimited.max_steps = 0;
  const SimulationResult whole = simulate(m, unlimited, &full);
  ASSERT_TRUE(whole.ok) << whole.error;
  ASSERT_GT(whole.bridges, 0);
  ASSERT_GT(whole.repartitions, 0);
  const long N = whole.steps + whole.bridges;
  std::printf("parallelogram: %ld integrator steps, %ld bridge steps, %ld repartitions\n", whole.steps,
              whole.bridges, whole.repartitions);

  SimulateOptions exact;
  exact.max_steps = N;
  FrameRecorder at_limit;
  const SimulationResult ok = simulate(m, exact, &at_limit);
  ASSERT_TRUE(ok.ok) << ok.error;
  EXPECT_EQ(ok.steps, whole.steps);
  EXPECT_EQ(ok.bridges, whole.bridges);
  EXPECT_EQ(at_limit.frames.size(), full.frames.size());

  for (const long limit : {N - 1, N / 2}) {
    SimulateOptions short_budget;
    short_budget.max_steps = limit;
    FrameRecorder rec;
    const SimulationResult r = simulate(m, short_budget, &rec);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.steps + r.bridges, limit);
    EXPECT_THAT(r.error, ::testing::HasSubstr("step limit"));
    EXPECT_THAT(r.error, ::testing::HasSubstr(std::to_string(limit) + " steps"));
    EXPECT_GT(r.failed_at, 0);
    EXPECT_LT(r.failed_at, 10);
    ASSERT_FALSE(rec.frames.empty());
    EXPECT_LE(rec.frames.back().t, r.failed_at + 1e-12);
    EXPECT_EQ(r.frames, static_cast<int>(rec.frames.size()));
    expect_same_frames(rec.frames, full.frames);
  }
}

// CVODE refuses a negative relative tolerance (the scene reader would not let one through): the
// run fails, after the first frame, with the call and its flag named.
// The progress line says how far, how many steps of what size, and how long is left at the rate so
// far: a crawling integrator (the parachute with K_N = -0.2 takes 10^-7 s steps at t = 0.4 s) shows
// as a tiny step and a large estimate, not as a silent stall.
TEST(Simulate, ProgressLineSaysTheStepSizeAndTheTimeLeft) {
  EXPECT_EQ(simulate_progress_line(0.4, 12.0, 60848, 2.1e-7, 20.0),
            "simulate: t = 0.4000 / 12.0000 s (3%), 60848 steps of 2.1e-07 s, 580.0 s left");
  EXPECT_EQ(simulate_progress_line(1.0, 2.0, 0, 0, 3.0), "simulate: t = 1.0000 / 2.0000 s (50%), 3.0 s left");
  EXPECT_EQ(simulate_progress_line(0.0, 2.0, 0, 0, 0.1), "simulate: t = 0.0000 / 2.0000 s (0%)");
  EXPECT_EQ(simulate_progress_line(2.0, 2.0, 10, 0.25, 5.0), "simulate: t = 2.0000 / 2.0000 s (100%), 10 steps of 0.25 s");
}

TEST(Simulate, FailingSundialsCallIsNamed) {
  Model m = load("pendulum.yaml");
  m.simulation.tolerance = -1;
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.interrupted);
  EXPECT_THAT(r.error, ::testing::HasSubstr("CVodeSStolerances"));
  EXPECT_THAT(r.error, ::testing::HasSubstr("CV_ILL_INPUT"));
  EXPECT_EQ(r.failed_at, 0.0);
  EXPECT_EQ(rec.frames.size(), 1u);
}

}  // namespace
}  // namespace gimbal
