// Starved and hostile output places, through the real program (issue 15): a full disk (a small
// tmpfs), a read-only folder, an output path that is a file, an earlier run directory of another
// scene, a folder that is not a run directory. Each is a clear error with its exit code, and
// nothing already written is lost or left half written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/cli/cli_test_support.h"

namespace gimbal::test {
namespace {

using ::testing::HasSubstr;

TEST(OutputPlaces, FullDiskDuringSimulateKeepsWholeFramesAndSaysSo) {
  // issue 15: into a 2 MB tmpfs simulate exited 0 with truncated CSVs and an empty summary.json.
  // 64 KiB fill after about 190 of the 601 frames (measured: 192).
  const fs::path dir = scratch_dir("full_disk_simulate");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(20));
  TmpfsMount disk(dir / "disk", "size=64k");
  if (!disk.ok()) GTEST_SKIP() << "cannot mount a tmpfs here (" << disk.why() << "): the full-disk case is untested";
  const fs::path run = dir / "disk" / "run";
  const Finished f = run_gimbal({"simulate", scene.string(), "-o", run.string(), "-q"}, dir / "simulate.log");
  EXPECT_EQ(f.exit_code, 3) << f.output;
  EXPECT_THAT(f.output, HasSubstr("write failed: No space left on device"));
  const int rows = complete_rows(run / "trajectory.csv");
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 601);
  EXPECT_EQ(complete_rows(run / "outputs.csv"), rows);  // both files end at the same frame
  const auto summary = read_json(run / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["frames"], rows);
  EXPECT_THAT(summary["error"].get<std::string>(), HasSubstr("No space left on device"));
  EXPECT_THAT(f.output, HasSubstr("the " + std::to_string(rows) + " frames up to t = "));
}

TEST(OutputPlaces, FullDiskDuringRenderEncodeAndPlotLeavesNoBrokenFile) {
  // issue 15: encode and plot on a full disk exited 4 with misleading messages and broken files.
  const fs::path dir = scratch_dir("full_disk_render");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(2));
  const fs::path src = dir / "run";
  ASSERT_EQ(run_gimbal({"simulate", scene.string(), "-o", src.string(), "-q"}, dir / "simulate.log").exit_code, 0);
  ASSERT_EQ(run_gimbal({"render", src.string(), "-q"}, dir / "render.log").exit_code, 0);
  long run_bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(src))
    if (e.is_regular_file()) run_bytes += long((e.file_size() + 4095) / 4096 * 4096);

  // render: a disk with room for the run and a few of its 61 frames
  {
    TmpfsMount disk(dir / "disk1", "size=" + std::to_string(run_bytes / 2));
    if (!disk.ok()) GTEST_SKIP() << "cannot mount a tmpfs here (" << disk.why() << ")";
    fs::copy(src / "model.json", dir / "disk1");
    fs::copy(src / "trajectory.csv", dir / "disk1");
    const Finished f = run_gimbal({"render", (dir / "disk1").string(), "--size", "640x480", "-q"}, dir / "r.log");
    EXPECT_EQ(f.exit_code, 4) << f.output;
    EXPECT_THAT(f.output, HasSubstr("write failed (No space left on device)"));
    EXPECT_LT(complete_pngs(dir / "disk1" / "frames" / "front"), 61);
  }
  // encode and plot: a disk with the frames and nothing more
  TmpfsMount disk(dir / "disk2", "size=" + std::to_string(run_bytes + 4096));
  ASSERT_TRUE(disk.ok());
  fs::copy(src, dir / "disk2", fs::copy_options::recursive);
  {  // fill what is left
    std::ofstream fill(dir / "disk2" / "fill.bin", std::ios::binary);
    const std::string block(4096, 'x');
    for (int k = 0; k < 1000 && fill; ++k) fill << block << std::flush;
  }
  const Finished enc = run_gimbal({"encode", (dir / "disk2").string(), "-q"}, dir / "e.log");
  EXPECT_EQ(enc.exit_code, 4) << enc.output;
  EXPECT_THAT(enc.output, HasSubstr("ffmpeg failed"));
  EXPECT_THAT(enc.output, HasSubstr("No space left on device"));
  EXPECT_FALSE(fs::exists(dir / "disk2" / "pendulum.mp4"));
  const Finished plot = run_gimbal({"plot", (dir / "disk2").string(), "--y", "pivot.fx", "-q"}, dir / "p.log");
  EXPECT_EQ(plot.exit_code, 4) << plot.output;
  EXPECT_FALSE(fs::exists(dir / "disk2" / "plots" / "pivot.fx.png"));
  EXPECT_EQ(complete_pngs(dir / "disk2" / "frames" / "front"), 61);  // what was there is intact
}

TEST(OutputPlaces, ReadOnlyFolderIsExitTwoBeforeAnyWork) {
  const fs::path dir = scratch_dir("read_only");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(1));
  TmpfsMount ro(dir / "ro", "size=64k", /*read_only=*/true);
  if (!ro.ok()) GTEST_SKIP() << "cannot mount a read-only tmpfs here (" << ro.why() << ")";
  Finished f = run_gimbal({"simulate", scene.string(), "-o", (dir / "ro" / "run").string()}, dir / "a.log");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("ro/run: cannot create the run directory: Read-only file system"));
  f = run_gimbal({"simulate", scene.string(), "-o", (dir / "ro").string()}, dir / "b.log");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("ro: cannot write in the run directory: Read-only file system"));
}

TEST(OutputPlaces, OutputPathThatIsAFileIsExitTwo) {
  const fs::path dir = scratch_dir("output_is_file");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(1));
  write_text(dir / "taken", "a file\n");
  Finished f = run_gimbal({"simulate", scene.string(), "-o", (dir / "taken").string()}, dir / "a.log");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("taken: is a file, not a folder"));
  EXPECT_EQ(read_text(dir / "taken"), "a file\n");
  f = run_gimbal({"simulate", scene.string(), "-o", (dir / "taken" / "run").string()}, dir / "b.log");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("cannot create the run directory"));
}

TEST(OutputPlaces, RunOfAnotherSceneReplacesTheEarlierRunWhole) {
  // issue 15: `gimbal run` of a second scene into the first one's directory kept the first one's
  // frames, videos and plots beside the new ones, and encode mixed them.
  const fs::path dir = scratch_dir("other_scene");
  const fs::path a = write_text(dir / "pendulum.yaml", pendulum_scene(1));
  const fs::path b = write_text(dir / "box.yaml", box_scene(0.5));
  const fs::path run = dir / "run";
  ASSERT_EQ(run_gimbal({"run", a.string(), "-o", run.string(), "-q"}, dir / "a.log").exit_code, 0);
  ASSERT_TRUE(fs::exists(run / "pendulum.mp4"));
  ASSERT_TRUE(fs::exists(run / "plots" / "reaction.png"));
  write_text(run / "frames" / "front" / "000099.png", "stale");  // a stale frame past the new run's end
  write_text(run / "notes.txt", "mine\n");                           // not gimbal's: kept
  const Finished f = run_gimbal({"run", b.string(), "-o", run.string(), "-q"}, dir / "b.log");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_FALSE(fs::exists(run / "pendulum.mp4"));
  EXPECT_FALSE(fs::exists(run / "plots"));
  EXPECT_FALSE(fs::exists(run / "frames" / "front"));
  EXPECT_TRUE(fs::exists(run / "box.mp4"));
  EXPECT_EQ(complete_pngs(run / "frames" / "side"), 16);  // 0.5 s at 30 fps
  EXPECT_EQ(read_json(run / "model.json")["name"], "box");
  EXPECT_EQ(read_text(run / "notes.txt"), "mine\n");
}

TEST(OutputPlaces, FolderThatIsNotARunDirectoryIsRefused) {
  const fs::path dir = scratch_dir("not_a_run");
  const fs::path scene = write_text(dir / "pendulum.yaml", pendulum_scene(1));
  fs::create_directories(dir / "photos");
  write_text(dir / "photos" / "holiday.mp4", "precious");
  const Finished f = run_gimbal({"simulate", scene.string(), "-o", (dir / "photos").string()}, dir / "a.log");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("photos: a folder with other contents, not a run directory"));
  EXPECT_EQ(read_text(dir / "photos" / "holiday.mp4"), "precious");
  EXPECT_FALSE(fs::exists(dir / "photos" / "model.json"));
}

}  // namespace
}  // namespace gimbal::test
