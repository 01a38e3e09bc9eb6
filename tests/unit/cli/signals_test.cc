// SIGINT and SIGTERM during simulate, render, encode and run, and SIGKILL during simulate, through
// the real program (issue 15, docs/cli.md "Interruption"): the work stops at the next frame, every
// file is whole (no half CSV row, no half PNG or video), summary.json says "interrupted" and when,
// and the exit code is 130 (SIGINT) or 143 (SIGTERM). A killed run still renders, and says it is
// partial.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/cli/cli_test_support.h"

namespace gimbal::test {
namespace {

using ::testing::HasSubstr;

// Lines in a file so far (0 when it does not exist yet).
long lines_in(const fs::path& file) {
  const std::string t = read_text(file);
  return std::count(t.begin(), t.end(), '\n');
}

std::vector<std::string> gimbal_argv(std::vector<std::string> args) {
  args.insert(args.begin(), gimbal_program().string());
  return args;
}

// A long simulation (1e4 s, 300 001 frames) signalled once its trajectory has 50 rows.
void interrupt_simulate(int sig, int expected_code, const std::string& name) {
  const fs::path dir = scratch_dir("signal_simulate_" + name);
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(10000));
  const fs::path run = dir / "run";
  Child c(gimbal_argv({"simulate", scene.string(), "-o", run.string(), "-q"}), dir / "log");
  ASSERT_TRUE(c.started());
  ASSERT_TRUE(wait_until([&] { return lines_in(run / "trajectory.csv") > 50; }, 60));
  c.signal(sig);
  const Finished f = c.wait(30);
  EXPECT_EQ(f.exit_code, expected_code) << f.output;
  EXPECT_THAT(f.output, HasSubstr("simulation interrupted by " + name + " at t = "));
  const int rows = complete_rows(run / "trajectory.csv");
  EXPECT_EQ(complete_rows(run / "outputs.csv"), rows);
  const auto summary = read_json(run / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_EQ(summary["signal"], name);
  EXPECT_EQ(summary["frames"], rows);
  EXPECT_NEAR(summary["interrupted_at"].get<double>(), (rows - 1) / 30.0, 1e-9);  // the last row's time
  EXPECT_LT(rows, 300001);
}

TEST(Signals, SigintDuringSimulateEndsItWithWholeFilesAndExit130) { interrupt_simulate(SIGINT, 130, "SIGINT"); }

TEST(Signals, SigtermDuringSimulateEndsItWithWholeFilesAndExit143) { interrupt_simulate(SIGTERM, 143, "SIGTERM"); }

// A run directory with `seconds` of the pendulum at 30 fps, for the render-stage cases.
fs::path simulated(const std::string& name, double seconds) {
  const fs::path dir = scratch_dir(name);
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(seconds));
  const Finished f = run_gimbal({"simulate", scene.string(), "-o", (dir / "run").string(), "-q"}, dir / "sim.log");
  EXPECT_EQ(f.exit_code, 0) << f.output;
  return dir / "run";
}

TEST(Signals, SigtermDuringRenderKeepsTheWholeFramesSoFar) {
  const fs::path run = simulated("signal_render", 20);  // 601 frames
  const fs::path frames = run / "frames" / "front";
  Child c(gimbal_argv({"render", run.string(), "--size", "320x240", "-q"}), run.parent_path() / "log");
  ASSERT_TRUE(wait_until([&] { return fs::exists(frames / "000003.png"); }, 60));
  c.signal(SIGTERM);
  const Finished f = c.wait(30);
  EXPECT_EQ(f.exit_code, 143) << f.output;
  EXPECT_THAT(f.output, HasSubstr("render front interrupted by SIGTERM after "));
  const int n = complete_pngs(frames);
  EXPECT_GE(n, 4);
  EXPECT_LT(n, 601);
  char last[32];
  std::snprintf(last, sizeof last, "%06d.png", n - 1);
  EXPECT_TRUE(fs::exists(frames / last));  // numbered from 0 without gaps
}

TEST(Signals, SigintDuringEncodeLeavesNoPartialVideo) {
  const fs::path run = simulated("signal_encode", 20);
  ASSERT_EQ(run_gimbal({"render", run.string(), "--size", "320x240", "-q"}, run.parent_path() / "r.log").exit_code, 0);
  const fs::path log = run.parent_path() / "log";
  Child c(gimbal_argv({"encode", run.string(), "--format", "webm"}), log);
  // signalled once it says it encodes (FFmpeg started), and while VP9 of 601 frames takes seconds
  ASSERT_TRUE(wait_until([&] { return read_text(log).find("encode front ->") != std::string::npos; }, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(c.running()) << "encode finished before the signal; the case needs a longer video";
  c.signal(SIGINT);
  const Finished f = c.wait(30);
  EXPECT_EQ(f.exit_code, 130) << f.output;
  EXPECT_THAT(f.output, HasSubstr("encoding interrupted by SIGINT; the incomplete video was removed"));
  EXPECT_FALSE(fs::exists(run / "pendulum.webm"));
}

TEST(Signals, SigintDuringRunStopsBeforeRendering) {
  const fs::path dir = scratch_dir("signal_run");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(10000));
  const fs::path run = dir / "run";
  Child c(gimbal_argv({"run", scene.string(), "-o", run.string(), "-q"}), dir / "log");
  ASSERT_TRUE(wait_until([&] { return lines_in(run / "trajectory.csv") > 50; }, 60));
  c.signal(SIGINT);
  const Finished f = c.wait(30);
  EXPECT_EQ(f.exit_code, 130) << f.output;
  EXPECT_EQ(read_json(run / "summary.json")["status"], "interrupted");
  EXPECT_FALSE(fs::exists(run / "frames"));
  EXPECT_FALSE(fs::exists(run / "pendulum.mp4"));
}

TEST(Signals, KilledRunStillRendersAndSaysItIsPartial) {
  const fs::path dir = scratch_dir("signal_kill");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(10000));
  const fs::path run = dir / "run";
  Child c(gimbal_argv({"simulate", scene.string(), "-o", run.string(), "-q"}), dir / "log");
  ASSERT_TRUE(wait_until([&] { return lines_in(run / "trajectory.csv") > 20; }, 60));
  c.signal(SIGKILL);
  EXPECT_EQ(c.wait(30).exit_code, 128 + SIGKILL);
  EXPECT_EQ(read_json(run / "summary.json")["status"], "running");  // written at the start
  // Whatever the kill cut, the reader takes the whole rows and says what it left out. Cut the last
  // row in two as a kill in the middle of a write would.
  std::string traj = read_text(run / "trajectory.csv");
  const long rows = std::count(traj.begin(), traj.end(), '\n') - 1;
  write_text(run / "trajectory.csv", traj + traj.substr(traj.rfind('\n', traj.size() - 2) + 1, 20));
  const Finished f = run_gimbal({"render", run.string(), "--size", "64x48", "--to", "0.5"}, dir / "render.log");
  EXPECT_EQ(f.exit_code, 0) << f.output;
  EXPECT_THAT(f.output, HasSubstr("trajectory.csv: " + std::to_string(rows + 2) +
                                  ": the last line is incomplete (no end of line: the run was stopped while writing it)"));
  EXPECT_THAT(f.output, HasSubstr("says the simulation is still running (or was killed): the run may be partial"));
  EXPECT_EQ(complete_pngs(run / "frames" / "front"), 16);
}

}  // namespace
}  // namespace gimbal::test
