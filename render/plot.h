#pragma once
// `gimbal plot`: PNG line plots of outputs.csv and trajectory.csv columns with gnuplot (pngcairo),
// written with the gnuplot script and its data next to them in RUN/plots/. Columns may come from
// either file (both have one row per frame); the axes say each column's unit (model.json
// "columns"); the script finds its data next to itself, so it runs from any folder.
#include <filesystem>
#include <string>
#include <vector>

#include "render/run_reader.h"

namespace gimbal::render {

struct PlotOptions {
  std::vector<std::string> y;      // columns to draw
  std::string x = "t";
  std::string title;               // default: the scene name
  std::string name;                // file stem; default: the y columns joined
  int width = 1000, height = 600;
  std::filesystem::path out_dir;   // default RUN/plots
};

// A column's unit and quantity: model.json "columns", else guessed from the name (older runs).
ColumnInfo column_info(const RunData& run, const std::string& column);
// "crank.x (m)", "kinetic (J)", "bob_y".
std::string column_label(const RunData& run, const std::string& column);

// The plot's data: x then each y, row by row, from whichever table has each column. InputError
// listing the columns there are when a column is in neither.
struct PlotData {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
PlotData plot_data(const RunData& run, const PlotOptions& options);

// The gnuplot script of a plot whose data is <stem>.csv next to it (pure text, for tests).
std::string plot_script(const RunData& run, const PlotOptions& options, const std::string& stem);

// Draws the plot; returns the PNG path. RenderError when gnuplot is missing or fails.
std::filesystem::path make_plot(const RunData& run, const PlotOptions& options);

}  // namespace gimbal::render
