// Determinism (docs/run_directory.md, "Determinism"): the same scene run twice on the same
// machine gives a byte-identical run directory: model.json, the CSVs, the frames, the video, the
// strip, the plots. The one exception is summary.json's wall_time_s, a measurement.
#include <gtest/gtest.h>

#include <map>

#include "tests/unit/cli/cli_test_support.h"

namespace gimbal::test {
namespace {

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_text(e.path());
  return out;
}

TEST(Determinism, TwoRunsGiveByteIdenticalRunDirectories) {
  const fs::path dir = scratch_dir("determinism");
  const std::string scene = write_text(dir / "pendulum.yaml", pendulum_scene(1)).string();
  const fs::path run = dir / "run";
  const std::vector<std::string> args = {"run", scene, "-o", run.string(), "-q"};
  ASSERT_EQ(run_gimbal(args, dir / "first.log").exit_code, 0);
  const auto first = files_of(run);
  ASSERT_EQ(run_gimbal(args, dir / "second.log").exit_code, 0);  // into the same folder: replaced whole
  const auto second = files_of(run);

  ASSERT_EQ(first.size(), second.size());
  int frames = 0;
  for (const auto& [name, bytes] : first) {
    ASSERT_EQ(second.count(name), 1u) << name;
    frames += name.rfind("frames/", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".png";
    if (name == "summary.json") {
      auto a = nlohmann::json::parse(bytes), b = nlohmann::json::parse(second.at(name));
      EXPECT_GT(a["wall_time_s"].get<double>(), 0.0);
      a.erase("wall_time_s");
      b.erase("wall_time_s");
      EXPECT_EQ(a, b);
      continue;
    }
    EXPECT_TRUE(bytes == second.at(name)) << name << " differs between two runs";
  }
  EXPECT_EQ(frames, 31);  // 1 s at 30 fps
  EXPECT_EQ(first.count("pendulum.mp4"), 1u);
  EXPECT_EQ(first.count("strip.png"), 1u);
  EXPECT_EQ(first.count("plots/reaction.png"), 1u);
}

}  // namespace
}  // namespace gimbal::test
