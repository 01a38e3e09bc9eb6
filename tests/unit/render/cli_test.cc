// The render subcommands end to end through a `gimbal` with only them (gimbal_render_cli): exit
// codes (0, 1 for diff, 2 bad arguments, 4 render errors), messages naming files, partial runs.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "render/progress.h"
#include "render/video.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
namespace fs = std::filesystem;

ProcessResult gimbal(std::vector<std::string> args) {
  args.insert(args.begin(), (gimbal::test::binary_dir() / "gimbal_render_cli").string());
  return run_process(args, "build the gimbal_render_cli target");
}

fs::path copy_case(const std::string& name, const std::string& test) {
  const fs::path dir = gimbal::test::scratch_dir(test);
  fs::copy(case_dir(name), dir, fs::copy_options::recursive);
  return dir;
}

TEST(RenderCli, RenderWritesFramesAndIsQuietWhenAsked) {
  const fs::path run = copy_case("panels", "cli_render");
  const ProcessResult r = gimbal({"render", run.string(), "--size", "64x48", "--view", "side", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_TRUE(fs::exists(run / "frames" / "side" / "000015.png"));
  const ProcessResult loud = gimbal({"render", run.string(), "--size", "64x48", "--view", "top"});
  EXPECT_NE(loud.output.find("render top: 16/16 frames"), std::string::npos) << loud.output;
}

TEST(RenderCli, ProgressLinesSayHowLongIsLeft) {
  EXPECT_EQ(Progress::line("render iso", 100, 300, "frames", 4.0), "render iso: 100/300 frames, 4.0 s, 8.0 s left");
  EXPECT_EQ(Progress::line("render iso", 300, 300, "frames", 12.25), "render iso: 300/300 frames, 12.2 s");
  const fs::path run = copy_case("panels", "cli_encode_progress");
  ASSERT_EQ(gimbal({"render", run.string(), "--size", "64x48", "--view", "side", "-q"}).exit_code, 0);
  const ProcessResult e = gimbal({"encode", run.string()});
  EXPECT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("encode side: 16/16 frames"), std::string::npos) << e.output;
}

TEST(RenderCli, UnknownNamesSayWhatWasMeant) {
  const fs::path run = copy_case("panels", "cli_did_you_mean");
  const ProcessResult cmd = gimbal({"rendr", run.string()});
  EXPECT_EQ(cmd.exit_code, 2);
  EXPECT_NE(cmd.output.find("unknown command 'rendr' (did you mean 'render'?)"), std::string::npos) << cmd.output;
  const ProcessResult view = gimbal({"render", run.string(), "--view", "sied", "-q"});
  EXPECT_EQ(view.exit_code, 2);
  EXPECT_NE(view.output.find("did you mean 'side'?"), std::string::npos) << view.output;
  const ProcessResult magnify = gimbal({"render", run.string(), "--magnify", "-2", "-q"});
  EXPECT_EQ(magnify.exit_code, 2);
  EXPECT_NE(magnify.output.find("--magnify: expected a number > 0"), std::string::npos) << magnify.output;
  EXPECT_EQ(gimbal({"render", run.string(), "--force-scale", "0", "-q"}).exit_code, 2);
  EXPECT_EQ(gimbal({"strip", run.string(), "--grid", "2by3", "-q"}).exit_code, 2);
  EXPECT_EQ(gimbal({"encode", run.string(), "--speed", "-1", "-q"}).exit_code, 2);
}

TEST(RenderCli, PresetsAreReachableWhenACameraHasTheirName) {
  // An older run directory whose camera is called "front": "front" is the camera, "preset:front"
  // the preset, and the two differ.
  const fs::path run = copy_case("flexible", "cli_preset_namespace");
  ASSERT_EQ(gimbal({"render", run.string(), "--size", "64x48", "--view", "front", "--view", "preset:front", "-q"}).exit_code, 0);
  const Image cam = read_png(run / "frames" / "front" / "000000.png");
  const Image preset = read_png(run / "frames" / "preset:front" / "000000.png");
  EXPECT_NE(cam.pixels, preset.pixels);
}

TEST(RenderCli, BadArgumentsExitTwo) {
  const fs::path run = copy_case("panels", "cli_badargs");
  EXPECT_EQ(gimbal({"render", run.string(), "--size", "12by4"}).exit_code, 2);
  const ProcessResult view = gimbal({"render", run.string(), "--view", "diagonal"});
  EXPECT_EQ(view.exit_code, 2);
  EXPECT_NE(view.output.find("unknown view \"diagonal\""), std::string::npos) << view.output;
  EXPECT_EQ(gimbal({"render"}).exit_code, 2);
  EXPECT_EQ(gimbal({"encode", run.string(), "--format", "avi"}).exit_code, 2);
  EXPECT_EQ(gimbal({"plot", run.string(), "--y", "no.such.column"}).exit_code, 2);
}

TEST(RenderCli, BadRunDirectoriesExitFourNamingTheFile) {
  const ProcessResult missing = gimbal({"render", "/nonexistent/run"});
  EXPECT_EQ(missing.exit_code, 4);
  EXPECT_NE(missing.output.find("/nonexistent/run"), std::string::npos);

  const fs::path nan = copy_case("panels", "cli_nan");
  {
    std::ofstream f(nan / "trajectory.csv", std::ios::app);
    f << "0.5,nan,0,0.1,1,0,0,0\n0.53,1,0,0.1,1,0,0,0\n";
  }
  const ProcessResult r = gimbal({"render", nan.string(), "-q"});
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("trajectory.csv: 18: field 2 (block.x) is nan, not a finite number"), std::string::npos) << r.output;

  const fs::path mesh = copy_case("primitives", "cli_missing_mesh");
  fs::remove(mesh / "meshes" / "tetra.stl");
  const ProcessResult m = gimbal({"render", mesh.string(), "-q"});
  EXPECT_EQ(m.exit_code, 4);
  EXPECT_NE(m.output.find("tetra.stl: mesh file not found"), std::string::npos) << m.output;

  const fs::path truncated = copy_case("panels", "cli_truncated");
  std::ofstream(truncated / "model.json") << "{\"format\": \"gimbal-model/1\", \"bodies\": [";
  const ProcessResult t = gimbal({"render", truncated.string(), "-q"});
  EXPECT_EQ(t.exit_code, 4);
  EXPECT_NE(t.output.find("model.json: not valid JSON"), std::string::npos) << t.output;
}

TEST(RenderCli, UnwritableOutputFolderExitsFour) {
  if (geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  const fs::path run = copy_case("panels", "cli_readonly");
  chmod(run.c_str(), 0555);
  const ProcessResult r = gimbal({"render", run.string(), "-q"});
  chmod(run.c_str(), 0755);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("frames"), std::string::npos) << r.output;
}

TEST(RenderCli, OutputFolderThatIsAFileExitsFour) {
  const fs::path run = copy_case("panels", "cli_frames_file");
  std::ofstream(run / "frames") << "not a folder";
  const ProcessResult r = gimbal({"render", run.string(), "-q"});
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("cannot create folder"), std::string::npos) << r.output;
}

TEST(RenderCli, PartialRunRendersTheFramesItHas) {
  const fs::path run = copy_case("partial", "cli_partial");
  const ProcessResult r = gimbal({"render", run.string(), "--size", "64x48"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "frames" / "chase" / "000007.png"));
  EXPECT_FALSE(fs::exists(run / "frames" / "chase" / "000008.png"));
  EXPECT_NE(r.output.find("failed part-way"), std::string::npos) << r.output;
}

TEST(RenderCli, MissingFfmpegSaysHowToInstallIt) {
  const fs::path run = copy_case("panels", "cli_no_ffmpeg");
  ASSERT_EQ(gimbal({"render", run.string(), "--size", "64x48", "-q"}).exit_code, 0);
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  setenv("PATH", "/nonexistent", 1);   // the child inherits it: ffmpeg cannot be found
  const ProcessResult r = gimbal({"encode", run.string()});
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("ffmpeg not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("apt-get install ffmpeg"), std::string::npos) << r.output;
}

TEST(RenderCli, DiffExitsOneWhenImagesDifferAndWritesDiffImages) {
  const fs::path a = copy_case("panels", "cli_diff_a"), b = copy_case("panels", "cli_diff_b");
  ASSERT_EQ(gimbal({"render", a.string(), "--size", "64x48", "--view", "side", "-q"}).exit_code, 0);
  ASSERT_EQ(gimbal({"render", b.string(), "--size", "64x48", "--view", "side", "-q"}).exit_code, 0);
  const ProcessResult same = gimbal({"diff", a.string(), b.string()});
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("0 of 16 images differ"), std::string::npos) << same.output;
  ASSERT_EQ(gimbal({"render", b.string(), "--size", "64x48", "--view", "side", "--wireframe", "-q"}).exit_code, 0);
  const fs::path out = gimbal::test::scratch_dir("cli_diff_out");
  const ProcessResult differ = gimbal({"diff", a.string(), b.string(), "-o", out.string()});
  EXPECT_EQ(differ.exit_code, 1) << differ.output;
  EXPECT_NE(differ.output.find("FAIL"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "side" / "000000.diff.png"));
  // Two single images, with a loose enough tolerance to pass.
  const ProcessResult loose = gimbal({"diff", (a / "frames/side/000000.png").string(), (b / "frames/side/000000.png").string(),
                                      "--tolerance", "255", "--max-rms", "255", "-o", (out / "one.png").string()});
  EXPECT_EQ(loose.exit_code, 0) << loose.output;
  EXPECT_EQ(gimbal({"diff", "/nonexistent/a.png", (a / "frames/side/000000.png").string()}).exit_code, 4);
}

TEST(RenderCli, DiffPairsFramesByTimeAndRefusesDifferentTimes) {
  const fs::path a = copy_case("panels", "cli_diff_time_a"), b = copy_case("panels", "cli_diff_time_b");
  ASSERT_EQ(gimbal({"render", a.string(), "--size", "64x48", "--view", "side", "-q"}).exit_code, 0);
  // b renders from t = 0.2 s: its 000000.png is a's 000006.png (t = 6/30).
  ASSERT_EQ(gimbal({"render", b.string(), "--size", "64x48", "--view", "side", "--from", "0.2", "-q"}).exit_code, 0);
  const ProcessResult r = gimbal({"diff", b.string(), a.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;   // a's first six frames have no partner in b
  EXPECT_NE(r.output.find("side/000000.png ~ side/000006.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("only in B"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("differing 0.0000% (0 px), rms 0.0000, max 0  FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 of 16 images differ (frames paired by their time)"), std::string::npos) << r.output;
  // Two frames of different times: an error, not a comparison.
  const ProcessResult t = gimbal({"diff", (a / "frames/side/000000.png").string(), (b / "frames/side/000000.png").string()});
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("frames of different times are not compared"), std::string::npos) << t.output;
}

TEST(RenderCli, DiffWritesNothingIntoItsInputsAndSaysWhichLimitFailed) {
  const fs::path a = copy_case("panels", "cli_diff_limits_a"), b = copy_case("panels", "cli_diff_limits_b");
  ASSERT_EQ(gimbal({"render", a.string(), "--size", "64x48", "--view", "side", "-q"}).exit_code, 0);
  ASSERT_EQ(gimbal({"render", b.string(), "--size", "64x48", "--view", "side", "--wireframe", "-q"}).exit_code, 0);
  const fs::path fa = a / "frames/side/000003.png", fb = b / "frames/side/000003.png";
  const ProcessResult r = gimbal({"diff", fa.string(), fb.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("FAIL: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("of pixels differ by more than 2 (limit 0.1%)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rms "), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(a / "frames" / "side"))   // nothing new in the input
    EXPECT_EQ(e.path().string().find(".diff"), std::string::npos) << e.path();
  const ProcessResult inside = gimbal({"diff", a.string(), b.string(), "-o", (a / "frames" / "d").string()});
  EXPECT_EQ(inside.exit_code, 2) << inside.output;
  EXPECT_NE(inside.output.find("inside the input folder"), std::string::npos) << inside.output;
  EXPECT_EQ(gimbal({"diff", fa.string(), fb.string(), "--tolerance", "-1"}).exit_code, 2);
  EXPECT_EQ(gimbal({"diff", fa.string(), fb.string(), "--max-fraction", "1.5"}).exit_code, 2);
  EXPECT_EQ(gimbal({"diff", fa.string(), fb.string(), "--max-rms", "-0.1"}).exit_code, 2);
  const ProcessResult loose = gimbal({"diff", fa.string(), fb.string(), "--max-fraction", "1", "--max-rms", "255"});
  EXPECT_EQ(loose.exit_code, 0) << loose.output;
}

TEST(RenderCli, StripGhostAndPlot) {
  const fs::path run = copy_case("pendulum", "cli_strip");
  EXPECT_EQ(gimbal({"strip", run.string(), "--times", "0,0.5,1", "--size", "96x72", "-q"}).exit_code, 0);
  const Image strip = read_png(run / "strip.png");
  EXPECT_GT(strip.width, 3 * 96);
  EXPECT_LT(strip.width, 3 * 96 + 40);
  EXPECT_EQ(gimbal({"strip", run.string(), "--ghost", "--count", "4", "-q"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(run / "ghost.png"));
  // Rows and columns, a caption, own labels.
  EXPECT_EQ(gimbal({"strip", run.string(), "--count", "6", "--grid", "2x3", "--size", "96x72", "--caption", "six poses",
                    "--labels", "a,b,c,d,e,f", "-o", (run / "grid.png").string(), "-q"}).exit_code, 0);
  const Image grid = read_png(run / "grid.png");
  EXPECT_EQ(grid.width, 6 + 3 * (96 + 6));
  EXPECT_GT(grid.height, 2 * 72 + 30);
  EXPECT_EQ(gimbal({"strip", run.string(), "--count", "6", "--grid", "2x2", "-q"}).exit_code, 2);    // 4 tiles for 6
  EXPECT_EQ(gimbal({"strip", run.string(), "--count", "3", "--labels", "a,b", "-q"}).exit_code, 2);  // 2 labels for 3
  EXPECT_EQ(gimbal({"strip", run.string(), "--times", "0,abc"}).exit_code, 2);
  const ProcessResult p = gimbal({"plot", run.string(), "--y", "upper.x,lower.y", "--name", "links", "-q"});
  EXPECT_EQ(p.exit_code, 0) << p.output;
  const Image plot = read_png(run / "plots" / "links.png");
  EXPECT_EQ(plot.width, 1000);
  EXPECT_EQ(plot.height, 600);
}

TEST(RenderCli, DefaultsRenderEncodeStripAndPlot) {
  const fs::path run = copy_case("panels", "cli_defaults");
  // The scene's own plots (render.plots) come from model.json.
  nlohmann::json m;
  std::ifstream(run / "model.json") >> m;
  m["render"]["plots"] = {{{"name", "rail-force"}, {"y", {"rail.fz"}}, {"x", "t"}, {"title", "Rail reaction"}}};
  m["render"]["size"] = {96, 48};
  std::ofstream(run / "model.json") << m.dump();
  const ProcessResult r = gimbal({"defaults", run.string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "frames" / "side+top" / "000015.png"));
  EXPECT_TRUE(fs::exists(run / "slider.mp4"));
  EXPECT_TRUE(fs::exists(run / "strip.png"));
  EXPECT_TRUE(fs::exists(run / "plots" / "rail-force.png"));
}

}  // namespace
}  // namespace gimbal::render::test
