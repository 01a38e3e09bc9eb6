// The solver stage's command contract (docs/run_directory.md): exit codes 0 / 2 / 3, a run
// directory with every frame computed before a failure, and summary.json saying when and why.
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "solver/cli/simulate_command.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int count_lines(const fs::path& p) {
  std::ifstream f(p);
  int n = 0;
  for (std::string line; std::getline(f, line);) ++n;
  return n;
}

// A crank of 1 m driven at 1 rad/s pulls, through a 0.5 m massless link (distance joint), a
// slider along x. The link can only reach while sin θ <= 0.5: the position analysis must fail
// just after t = π/6 = 0.5236 s. Frames at 30 fps: t = 0 … 0.5 (16 frames) are computable.
constexpr const char* kLockingSlider = R"(format: gimbal-scene/1
name: locking-slider
gravity: [0, 0, 0]
bodies:
  - {name: crank, mass: 1, inertia: [0.01, 0.08, 0.08], position: [0.5, 0, 0]}
  - {name: slider, mass: 1, inertia: [0.01, 0.01, 0.01], position: [1.5, 0, 0]}
joints:
  - {name: pivot, type: revolute, body1: ground, body2: crank, at: [0, 0, 0], axis: [0, 0, 1], drive: "t"}
  - {name: guide, type: translational, body1: ground, body2: slider, at: [1.5, 0, 0], axis: [1, 0, 0]}
  - {name: link, type: distance, body1: crank, point1: [0.5, 0, 0], body2: slider, point2: [0, 0, 0]}
simulation: {end_time: 2, frame_rate: 30}
)";

TEST(SimulateCommand, FailureKeepsFramesAndSaysWhenAndWhy) {
  const fs::path dir = test::scratch_dir("locking_slider");
  const fs::path scene = dir / "locking.yaml";
  std::ofstream(scene) << kLockingSlider;
  SimulateArgs args;
  args.scene = scene.string();
  args.out_dir = (dir / "run").string();
  args.quiet = true;
  EXPECT_EQ(run_simulate(args), 3);
  EXPECT_EQ(count_lines(dir / "run" / "trajectory.csv"), 1 + 16);  // header + t = 0 … 0.5
  EXPECT_EQ(count_lines(dir / "run" / "outputs.csv"), 1 + 16);
  const auto summary = nlohmann::json::parse(read_file(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["frames"], 16);
  EXPECT_EQ(summary["degrees_of_freedom"], 0);
  const double failed_at = summary["failed_at"];
  EXPECT_GT(failed_at, 0.5236);   // just past the lock-up angle
  EXPECT_LT(failed_at, 0.54);     // at the next frame time, 16/30 s
  EXPECT_THAT(summary["error"].get<std::string>(), ::testing::HasSubstr("link"));
}

TEST(SimulateCommand, BadSceneIsExitCodeTwoWithFileAndLine) {
  const fs::path dir = test::scratch_dir("bad_scene");
  const fs::path scene = dir / "bad.yaml";
  std::ofstream(scene) << "format: gimbal-scene/1\nname: bad\nbodies:\n  - {name: b, mass: -1, inertia: [1, 1, 1]}\n";
  SimulateArgs args;
  args.scene = scene.string();
  args.out_dir = (dir / "run").string();
  args.quiet = true;
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_simulate(args), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, ::testing::HasSubstr("bad.yaml:4:"));
  EXPECT_THAT(err, ::testing::HasSubstr("mass"));
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

TEST(SimulateCommand, CompletedRunWritesTheRunDirectory) {
  const fs::path dir = test::scratch_dir("pendulum_run");
  SimulateArgs args;
  args.scene = (test::scenes_dir() / "pendulum.yaml").string();
  args.out_dir = dir.string();
  args.quiet = true;
  args.end_time = 1.0;
  args.sets = {};
  ASSERT_EQ(run_simulate(args), 0);
  for (const char* f : {"model.json", "trajectory.csv", "outputs.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  const int fps = 30;
  EXPECT_EQ(count_lines(dir / "trajectory.csv"), 1 + fps * 1 + 1);  // t = 0, 1/30, …, 1
  // The last row is at exactly t = 1 (dense output, not the nearest step).
  std::ifstream f(dir / "trajectory.csv");
  std::string line, last;
  while (std::getline(f, line)) last = line;
  EXPECT_EQ(last.substr(0, last.find(',')), "1");
}

// `gimbal check` counts every extra state it will integrate: the scene's own (states:) and the force
// elements' (a tire relaxing both slips carries two).
TEST(SimulateCommand, CheckCountsTheElementsStatesWithTheScenesOwn) {
  const fs::path dir = test::scratch_dir("check_states");
  const fs::path scene = dir / "wheel.yaml";
  std::ofstream(scene) << R"yaml(format: gimbal-scene/1
name: wheel
gravity: [0, 0, -9.81]
roads:
  - {name: flat}
bodies:
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3], velocity: [10, 0, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, width: 0.2, road: flat,
     radial: {stiffness: 2.0e5, damping: 2.0e4}, slip: {mu: [0.9, 0.7], cs: 5.0e4, calpha: 3.0e4, relaxation: [0.2, 0.3]}}
states:
  - {name: x, initial: 0, rate: "1"}
simulation: {end_time: 0.1}
)yaml";
  testing::internal::CaptureStdout();
  const int rc = run_check(scene.string(), {});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, ::testing::HasSubstr("extra states: 3\n"));
}

TEST(SimulateCommand, MalformedSetIsRejected) {
  EXPECT_THROW(parse_sets({"k"}), std::exception);
  EXPECT_THROW(parse_sets({"k=abc"}), std::exception);
  const auto s = parse_sets({"k=2.5"});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].first, "k");
  EXPECT_DOUBLE_EQ(s[0].second, 2.5);
}

}  // namespace
}  // namespace gimbal
