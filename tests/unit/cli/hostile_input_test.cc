// Issue 15's reproducers of inputs nobody meant to write, through the real program: each is a
// clean rejection with its exit code and a message that says where and what was expected, never
// a result that is wrong and says it completed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/cli/cli_test_support.h"

namespace gimbal::test {
namespace {

using ::testing::HasSubstr;

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir(std::string("hostile_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  // `gimbal args...` with the scene text written to dir/scene.yaml for "SCENE" in args.
  Finished gimbal(std::vector<std::string> args, const std::string& scene = pendulum_scene(1)) {
    const fs::path file = write_text(dir_ / "scene.yaml", scene);
    for (auto& a : args) {
      if (a == "SCENE") a = file.string();
      if (a == "RUN") a = (dir_ / "run").string();
    }
    return run_gimbal(args, dir_ / ("log" + std::to_string(++calls_)));
  }
  fs::path dir_;
  int calls_ = 0;
};

TEST_F(HostileInput, OverflowingSimulationSettingsAreBadInput) {
  // issue 15: both finished with exit 0, "completed" and one frame
  std::string s = pendulum_scene(1);
  const size_t sim = s.find("simulation: {");
  s.replace(sim, s.find('}', sim) - sim + 1, "simulation: {end_time: 1, frame_rate: 1e300}");
  Finished f = gimbal({"simulate", "SCENE", "-o", "RUN"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:10:13: error: simulation: end_time 1 s at frame_rate 1e+300 gives 1e+300 "
                                  "frames; at most 1000000"));
  s = pendulum_scene(1e10);
  f = gimbal({"simulate", "SCENE", "-o", "RUN"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:10:13: error: simulation: end_time 1e+10 s at frame_rate 30 gives 3e+11"));
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(HostileInput, EndTimeMustBeFinitePositiveAndWithinTheFrameLimit) {
  // issue 15: --end-time 1e10 and inf completed with one frame; -1 and nan were ignored
  for (const char* t : {"inf", "nan", "-1", "0"}) {
    const Finished f = gimbal({"simulate", "SCENE", "-o", "RUN", "--end-time", t});
    EXPECT_EQ(f.exit_code, 2) << t << ": " << f.output;
    EXPECT_THAT(f.output, HasSubstr("gimbal simulate: --end-time " + std::string(t) + ": "));
    EXPECT_THAT(f.output, HasSubstr("expected a finite time > 0 (s)"));
  }
  Finished f = gimbal({"simulate", "SCENE", "-o", "RUN", "--end-time", "1e10"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--end-time 1e+10: 3e+11 frames at the scene's frame_rate 30; at most 1000000"));
  f = gimbal({"run", "SCENE", "-o", "RUN", "--end-time=-1"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  f = gimbal({"simulate", "SCENE", "-o", "RUN", "--set", "length=inf"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--set length=inf: expected name=number (a finite number)"));
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(HostileInput, StripCountOfTheSceneAndTheCommandLineAreBounded) {
  // issue 15: render.strip.count: 1e300 was stored as -2147483648
  std::string s = pendulum_scene(1);
  s.replace(s.find("render: {"), 9, "render: {strip: {count: 1e300}, ");
  Finished f = gimbal({"simulate", "SCENE", "-o", "RUN"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:12:25: error: render strip: count must be a whole number in 1..1000"));
  ASSERT_EQ(gimbal({"simulate", "SCENE", "-o", "RUN", "-q"}).exit_code, 0);
  f = gimbal({"strip", "RUN", "--count", "1000000"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--count: expected 1..1000 snapshots"));
}

TEST_F(HostileInput, ImageSizeAndStripTimesAreChecked) {
  ASSERT_EQ(gimbal({"simulate", "SCENE", "-o", "RUN", "-q"}).exit_code, 0);
  // issue 15: 4294967456x120 rendered 160x120 (the width wrapped around 2^32)
  Finished f = gimbal({"render", "RUN", "--size", "4294967456x120"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--size: expected WxH, each 8..8192, e.g. 1280x720, not \"4294967456x120\""));
  EXPECT_EQ(gimbal({"render", "RUN", "--size", "-64x48"}).exit_code, 2);
  EXPECT_EQ(gimbal({"render", "RUN", "--size", "64x"}).exit_code, 2);
  // issue 15: strip --times nan was accepted
  f = gimbal({"strip", "RUN", "--times", "0,nan"});
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--times: \"nan\" is not a finite time"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "frames"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "strip.png"));
}

TEST_F(HostileInput, DuplicateKeysAreRejectedWithTheirLine) {
  // issue 15: parameters: {m: 1, m: -5} gave a mass of -5; two points p, two cameras c
  std::string s = pendulum_scene(1);
  s.replace(s.find("parameters: {length: 1.0}"), 25, "parameters: {length: 1.0, length: -5}");
  Finished f = gimbal({"simulate", "SCENE", "-o", "RUN"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:3:27: error: key 'length' is given twice in this map (first on line 3)"));
  // issue 15: 3,000 duplicate keys took more than 15 s to reject
  s = pendulum_scene(1) + "states:\n  - name: s\n    rate: 0\n";
  for (int k = 0; k < 3000; ++k) s += "    initial: " + std::to_string(k) + "\n";
  f = gimbal({"check", "SCENE"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:17:5: error: state 's': key 'initial' is given twice (first on line 16)"));
  EXPECT_THAT(f.output, HasSubstr("2949 more errors not shown"));
}

TEST_F(HostileInput, InvalidUtf8NameIsLocated) {
  // issue 15: rejected with "[json.exception.type_error.316] invalid UTF-8 byte at index 1"
  std::string s = pendulum_scene(1);
  s.replace(s.find("name: bob"), 9, "name: b\xe9");  // Latin-1 é
  const Finished f = gimbal({"simulate", "SCENE", "-o", "RUN"}, s);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("scene.yaml:6:13: error: invalid UTF-8 byte 0xe9 (a scene file is UTF-8 text)"));
  EXPECT_THAT(f.output, ::testing::Not(HasSubstr("json.exception")));
}

TEST_F(HostileInput, CorruptFrameAmongTheFramesIsAnError) {
  // issue 15: a corrupt PNG among the frames was encoded as a copy of its neighbour with exit 0
  ASSERT_EQ(gimbal({"simulate", "SCENE", "-o", "RUN", "-q"}).exit_code, 0);
  ASSERT_EQ(gimbal({"render", "RUN", "-q"}).exit_code, 0);
  const fs::path frame = dir_ / "run" / "frames" / "front" / "000010.png";
  std::string png = read_text(frame);
  png[png.size() / 2] ^= 0x5a;  // one byte in the image data
  write_text(frame, png);
  Finished f = gimbal({"encode", "RUN"});
  EXPECT_EQ(f.exit_code, 4) << f.output;
  // byte 73: after the signature, IHDR and main's 40-byte gimbal:t text chunk (the frame's time)
  EXPECT_THAT(f.output, HasSubstr("000010.png: a broken PNG (the IDAT chunk at byte 73 is corrupt (CRC))"));
  write_text(frame, png.substr(0, png.size() - 20));  // cut off
  f = gimbal({"encode", "RUN"});
  EXPECT_EQ(f.exit_code, 4) << f.output;
  EXPECT_THAT(f.output, HasSubstr("000010.png: a broken PNG (cut off"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "pendulum.mp4"));
}

TEST_F(HostileInput, BadLastCsvRowIsReportedNotDropped) {
  // issue 15: NaN or text in the last row, or a last row cut mid-line, was dropped silently
  ASSERT_EQ(gimbal({"simulate", "SCENE", "-o", "RUN", "-q"}).exit_code, 0);  // 31 frames
  const fs::path traj = dir_ / "run" / "trajectory.csv";
  const std::string good = read_text(traj);
  const size_t last = good.rfind('\n', good.size() - 2) + 1;
  const std::string row = good.substr(last);
  const size_t c1 = row.find(','), c2 = row.find(',', c1 + 1);
  for (const std::string bad : {"nan", "0.5x"}) {
    write_text(traj, good.substr(0, last) + row.substr(0, c1 + 1) + bad + row.substr(c2));
    const Finished f = gimbal({"render", "RUN", "-q"});
    EXPECT_EQ(f.exit_code, 4) << f.output;
    EXPECT_THAT(f.output, HasSubstr("trajectory.csv: 32: ")) << bad;
  }
  write_text(traj, good + row.substr(0, row.size() / 2));  // a 32nd row cut mid-line
  const Finished f = gimbal({"render", "RUN", "-q"});
  EXPECT_EQ(f.exit_code, 0) << f.output;
  EXPECT_THAT(f.output, HasSubstr("warning: " + traj.string() + ": 33: the last line is incomplete"));
  EXPECT_THAT(f.output, HasSubstr("left out, 31 complete rows read"));
}

// issue 15: a pendulum started at 1e8 m/s ran for minutes with one row written, and at 1e5 m/s
// completed after 368,345 steps although the step limit said 100,000. The step budget of a run
// (SimulateOptions::max_steps, 1e6 integrator and bridge steps over all restarts) ends it: measured
// 5 s of CPU in a Release build, t = 0.0014 s reached.
TEST_F(HostileInput, RunawayRunIsBoundedByTheStepBudget) {
  std::string s = pendulum_scene(10);
  s.replace(s.find("position: [length, 0, 0]"), 24, "position: [length, 0, 0], velocity: [0, 1e8, 0]");
  const Finished f = gimbal({"simulate", "SCENE", "-o", "RUN", "-q"}, s);
  EXPECT_EQ(f.exit_code, 3) << f.output;
  EXPECT_THAT(f.output, HasSubstr("the step limit was reached: 1000000 steps"));
  const auto summary = read_json(dir_ / "run" / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["frames"], 1);
  EXPECT_LE(summary["steps"].get<long>(), 1000000);
}

}  // namespace
}  // namespace gimbal::test
