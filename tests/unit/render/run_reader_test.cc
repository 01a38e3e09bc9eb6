// The run-directory reader: CSV parsing and its errors (file:line), model.json fields, poses.
#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.h"
#include "render/run_reader.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
namespace fs = std::filesystem;

fs::path write_file(const std::string& test, const std::string& name, const std::string& text) {
  const fs::path dir = gimbal::test::scratch_dir(test);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RenderError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CsvReader, ReadsHeaderAndRows) {
  const auto f = write_file("csv_ok", "a.csv", "t,a.x,b\n0,1.5,-2e-3\n0.5,2.5,4\n");
  const Table t = read_csv(f);
  ASSERT_EQ(t.cols(), 3);
  EXPECT_EQ(t.rows, 2);
  EXPECT_EQ(t.find("a.x"), 1);
  EXPECT_EQ(t.find("nope"), -1);
  EXPECT_DOUBLE_EQ(t.at(0, 2), -2e-3);
  EXPECT_DOUBLE_EQ(t.at(1, 1), 2.5);
}

TEST(CsvReader, SeventeenDigitsReadBackExactly) {
  const double v = 0.1 + 0.2;
  char buf[64];
  std::snprintf(buf, sizeof buf, "t\n%.17g\n", v);
  EXPECT_EQ(read_csv(write_file("csv_exact", "a.csv", buf)).at(0, 0), v);
}

TEST(CsvReader, NanNamesFileLineAndColumn) {
  const auto f = write_file("csv_nan", "trajectory.csv", "t,a.x\n0,1\n0.1,nan\n");
  const std::string e = error_of([&] { read_csv(f); });
  EXPECT_NE(e.find("trajectory.csv: 3:"), std::string::npos) << e;
  EXPECT_NE(e.find("a.x"), std::string::npos) << e;
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
}

TEST(CsvReader, RaggedRowAndTextAreErrors) {
  EXPECT_NE(error_of([&] { read_csv(write_file("csv_ragged", "a.csv", "t,x\n0,1\n1\n2,3\n")); }).find("a.csv: 3: 1 fields, the header has 2"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_csv(write_file("csv_text", "a.csv", "t,x\n0,abc\n")); }).find("a.csv: 2: field 2 (x) is not a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_csv(write_file("csv_empty", "a.csv", "")); }).find("empty file"), std::string::npos);
  EXPECT_NE(error_of([&] { read_csv("/nonexistent/a.csv"); }).find("/nonexistent/a.csv: cannot open"), std::string::npos);
}

TEST(CsvReader, TruncatedLastLineIsDroppedWhenAllowed) {
  const auto f = write_file("csv_trunc", "a.csv", "t,x,y\n0,1,2\n0.1,1.");
  EXPECT_EQ(read_csv(f, true).rows, 1);
  EXPECT_NE(error_of([&] { read_csv(f, false); }).find("a.csv: 3:"), std::string::npos);
}

TEST(RunReader, ReadsTheGoldenCases) {
  const RunData run = read_run(case_dir("pendulum"));
  EXPECT_EQ(run.name, "double-pendulum");
  EXPECT_EQ(run.frames(), 31);
  ASSERT_EQ(run.bodies.size(), 2u);
  EXPECT_EQ(run.bodies[0].points.at("tip"), Vec3(0.25, 0, 0));
  EXPECT_TRUE(run.up.isApprox(Vec3(0, 1, 0)));
  EXPECT_EQ(run.render.views, std::vector<std::string>{"side"});
  ASSERT_EQ(run.render.trails.size(), 1u);
  EXPECT_EQ(run.trails[0].point, Vec3(0.25, 0, 0));  // named point resolved
  EXPECT_EQ(run.forces.at(0).type, "spring-damper");
  EXPECT_EQ(run.status, "completed");

  const RunData partial = read_run(case_dir("partial"));
  EXPECT_EQ(partial.status, "failed");
  EXPECT_EQ(partial.frames(), 8);
  const RunData flex = read_run(case_dir("flexible"));
  ASSERT_EQ(flex.flexible.size(), 1u);
  EXPECT_EQ(flex.flexible[0].frame_body, "root");
  EXPECT_EQ(flex.flexible[0].modes.size(), 2u);
  EXPECT_DOUBLE_EQ(flex.render.magnify, 20);
  const RunData panels = read_run(case_dir("panels"));
  ASSERT_TRUE(panels.outputs.has_value());
  EXPECT_EQ(panels.outputs->find("rail.fz"), 3);
}

TEST(RunReader, PosesFromEulerParameters) {
  const RunData run = read_run(case_dir("pendulum"));
  const PoseTable poses(run);
  const Pose p = poses.pose("upper", 0);
  EXPECT_NEAR(p.A.determinant(), 1.0, 1e-12);
  // The upper link's tip point (0.25, 0, 0) is the elbow, at distance 0.5 from the pivot.
  EXPECT_NEAR(p.apply(Vec3(0.25, 0, 0)).norm(), 0.5, 1e-12);
  EXPECT_TRUE(poses.pose("ground", 3).r.isZero());
}

TEST(RunReader, MissingFilesAndColumnsNameTheFile) {
  EXPECT_NE(error_of([] { read_run("/nonexistent/run"); }).find("/nonexistent/run: not a run directory"), std::string::npos);
  const fs::path empty = gimbal::test::scratch_dir("run_empty");
  EXPECT_NE(error_of([&] { read_run(empty); }).find("model.json: missing"), std::string::npos);

  const auto model = tiny_model("m", {{{"name", "b"}, {"visual", nlohmann::json::array()}}}, nlohmann::json::object());
  const fs::path dir = write_run_dir("run_missing_column", model, {"t", "b.x", "b.y", "b.z", "b.e0", "b.e1", "b.e2"},
                                     {{0, 0, 0, 0, 1, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(dir); }).find("trajectory.csv: missing column \"b.e3\""), std::string::npos);

  const fs::path bad = gimbal::test::scratch_dir("run_bad_json");
  std::ofstream(bad / "model.json") << "{\"name\": ";
  EXPECT_NE(error_of([&] { read_run(bad); }).find("model.json: not valid JSON"), std::string::npos);

  auto m2 = model;
  m2["bodies"][0]["visual"] = {{{"shape", "blob"}}};
  std::vector<std::string> cols = {"t"};
  for (const auto& c : body_columns("b")) cols.push_back(c);
  const fs::path d2 = write_run_dir("run_bad_shape", m2, cols, {{0, 0, 0, 0, 1, 0, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(d2); }).find("bodies[0].visual[0].shape: unknown shape \"blob\""), std::string::npos);
}

TEST(RunReader, ForcesAreDrawnByTheirDrawFieldOrTheirType) {
  auto model = tiny_model("f", {{{"name", "a"}, {"visual", nlohmann::json::array()}},
                                {{"name", "b"}, {"visual", nlohmann::json::array()}}}, nlohmann::json::object());
  const nlohmann::json ends = {{"body1", "a"}, {"point1", {0, 0, 0}}, {"body2", "b"}, {"point2", {0, 0, 0.1}}};
  nlohmann::json tire = ends, rope = ends, spring = ends, hidden = ends;
  tire.update({{"name", "t"}, {"type", "some-new-kind"}, {"draw", "helix"},
               {"visual", {{"radius", 0.05}, {"turns", 12}, {"color", "#ff8000"}}}});
  rope.update({{"name", "r"}, {"type", "string"}});           // no "draw": an older run directory
  spring.update({{"name", "s"}, {"type", "spring-damper"}});
  hidden.update({{"name", "h"}, {"type", "spring-damper"}, {"draw", "none"}});
  model["forces"] = {tire, rope, spring, hidden, {{"name", "g"}, {"type", "force"}, {"body1", "a"}, {"point1", {0, 0, 0}}}};
  std::vector<std::string> cols = {"t"};
  for (const char* b : {"a", "b"})
    for (const auto& c : body_columns(b)) cols.push_back(c);
  const RunData run = read_run(write_run_dir("run_force_draw", model, cols, {{0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}}));
  ASSERT_EQ(run.forces.size(), 5u);
  EXPECT_EQ(run.forces[0].draw, ForceDraw::kHelix);
  EXPECT_DOUBLE_EQ(run.forces[0].radius, 0.05);
  EXPECT_DOUBLE_EQ(run.forces[0].turns, 12);
  ASSERT_TRUE(run.forces[0].color.has_value());
  EXPECT_NEAR((*run.forces[0].color - Rgba(1.0, 128 / 255.0, 0, 1)).norm(), 0, 1e-12);
  EXPECT_EQ(run.forces[1].draw, ForceDraw::kLine);
  EXPECT_EQ(run.forces[2].draw, ForceDraw::kHelix);
  EXPECT_EQ(run.forces[3].draw, ForceDraw::kNone);
  EXPECT_EQ(run.forces[4].draw, ForceDraw::kNone);

  model["forces"] = {tire};
  model["forces"][0]["draw"] = "zigzag";
  const fs::path bad = write_run_dir("run_force_bad_draw", model, cols, {{0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(bad); }).find("forces[0].draw: expected \"helix\", \"line\" or \"none\""), std::string::npos);
  model["forces"][0]["draw"] = "line";
  model["forces"][0].erase("point2");
  const fs::path half = write_run_dir("run_force_no_end", model, cols, {{0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(half); }).find("needs body1, point1, body2 and point2"), std::string::npos);
}

TEST(RunReader, RenderSettingsErrorsNameTheField) {
  const auto model = tiny_model("m", {{{"name", "b"}, {"visual", nlohmann::json::array()}}},
                                {{"cameras", {{"c", {{"follow", "nobody"}}}}}});
  std::vector<std::string> cols = {"t"};
  for (const auto& c : body_columns("b")) cols.push_back(c);
  const fs::path dir = write_run_dir("run_bad_follow", model, cols, {{0, 0, 0, 0, 1, 0, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(dir); }).find("model.json: render.cameras.c.follow: unknown body \"nobody\""),
            std::string::npos);
  auto m2 = model;
  m2["render"] = {{"background", "#12345"}};
  const fs::path d2 = write_run_dir("run_bad_background", m2, cols, {{0, 0, 0, 0, 1, 0, 0, 0}});
  EXPECT_NE(error_of([&] { read_run(d2); }).find("render.background: expected sky, plain or \"#rrggbb\""), std::string::npos);
}

}  // namespace
}  // namespace gimbal::render::test
