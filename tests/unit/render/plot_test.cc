// Plots: axis labels from each column's unit (model.json "columns", else guessed from the name),
// columns of outputs.csv and trajectory.csv in one plot, and scripts that run from any folder.
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/errors.h"
#include "render/plot.h"
#include "render/video.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
namespace fs = std::filesystem;

// The panels case (a block on a rail, reactions in outputs.csv), with model.json "columns".
fs::path panels_with_columns(const std::string& test) {
  const fs::path dir = gimbal::test::scratch_dir(test);
  fs::copy(case_dir("panels"), dir, fs::copy_options::recursive);
  nlohmann::json m;
  std::ifstream(dir / "model.json") >> m;
  m["columns"] = {{"outputs.csv", {{{"name", "t"}, {"unit", "s"}, {"quantity", "time"}},
                                   {{"name", "rail.fz"}, {"unit", "N"}, {"quantity", "force"}},
                                   {{"name", "constraint_error"}, {"unit", ""}, {"quantity", "constraint error"}}}},
                  {"trajectory.csv", {{{"name", "block.x"}, {"unit", "m"}, {"quantity", "position"}},
                                      {{"name", "block.e0"}, {"unit", ""}, {"quantity", "Euler parameter"}}}}};
  std::ofstream(dir / "model.json") << m.dump();
  return dir;
}

TEST(Plot, LabelsCarryEachColumnsUnit) {
  const RunData run = read_run(panels_with_columns("plot_labels"));
  EXPECT_EQ(column_label(run, "rail.fz"), "rail.fz (N)");
  EXPECT_EQ(column_label(run, "block.x"), "block.x (m)");
  EXPECT_EQ(column_label(run, "block.e0"), "block.e0");       // no unit: the name alone
  EXPECT_EQ(column_label(read_run(case_dir("panels")), "rail.tz"), "rail.tz (N m)");   // guessed (no "columns")
  PlotOptions o;
  o.x = "block.x";
  o.y = {"rail.fz"};
  const std::string one = plot_script(run, o, "p");
  EXPECT_NE(one.find("set xlabel 'block.x (m)'"), std::string::npos) << one;   // the x axis is named
  EXPECT_NE(one.find("set ylabel 'force (N)'"), std::string::npos) << one;
  o.y = {"rail.fz", "block.x"};   // two units: the second on the right-hand axis
  const std::string two = plot_script(run, o, "p");
  EXPECT_NE(two.find("set ylabel 'force (N)'"), std::string::npos) << two;
  EXPECT_NE(two.find("set y2label 'position (m)'"), std::string::npos) << two;
  EXPECT_NE(two.find("using 1:3 axes x1y2"), std::string::npos) << two;
  o.y = {"rail.fz", "block.x", "block.e0"};   // three: no y label claims a unit; the key says each
  const std::string three = plot_script(run, o, "p");
  EXPECT_EQ(three.find("set ylabel"), std::string::npos) << three;
  EXPECT_NE(three.find("title 'rail.fz (N)'"), std::string::npos) << three;
}

TEST(Plot, ColumnsOfBothFilesInOnePlot) {
  const RunData run = read_run(panels_with_columns("plot_mixed"));
  PlotOptions o;
  o.x = "block.x";                  // trajectory.csv
  o.y = {"rail.fz", "block.z"};     // outputs.csv and trajectory.csv
  const PlotData d = plot_data(run, o);
  ASSERT_EQ(d.rows.size(), size_t(run.frames()));
  for (int r = 0; r < run.frames(); ++r) {
    EXPECT_EQ(d.rows[size_t(r)][0], run.trajectory.at(r, run.trajectory.find("block.x")));
    EXPECT_EQ(d.rows[size_t(r)][1], run.outputs->at(r, run.outputs->find("rail.fz")));
  }
  o.y = {"rail.fz", "no.such"};
  EXPECT_THROW(plot_data(run, o), InputError);
}

TEST(Plot, SavedScriptRunsFromAnyFolder) {
  const fs::path dir = panels_with_columns("plot_anywhere");
  PlotOptions o;
  o.y = {"rail.fz"};
  o.name = "rail";
  const fs::path png = make_plot(read_run(dir), o);
  ASSERT_TRUE(fs::exists(png));
  // The plots folder moved elsewhere, the script run from yet another folder: it draws again.
  const fs::path moved = gimbal::test::scratch_dir("plot_anywhere_moved") / "plots";
  fs::copy(dir / "plots", moved, fs::copy_options::recursive);
  fs::remove(moved / "rail.png");
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const ProcessResult r = run_process({"gnuplot", (moved / "rail.gp").string()}, "install gnuplot");
  fs::current_path(cwd);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(moved / "rail.png"));
  EXPECT_EQ(read_png(moved / "rail.png").width, 1000);
}

}  // namespace
}  // namespace gimbal::render::test
