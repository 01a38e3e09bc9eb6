#pragma once
// `gimbal plot`: PNG line plots of outputs.csv (or trajectory.csv) columns with gnuplot (pngcairo),
// written with the gnuplot script next to them in RUN/plots/.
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

// The table (outputs.csv, then trajectory.csv) that has x and every y column; InputError listing
// the columns there are when none has them all.
const Table& plot_table(const RunData& run, const PlotOptions& options);

// The gnuplot script of a plot (pure text, for tests).
std::string plot_script(const Table& table, const PlotOptions& options, const std::filesystem::path& png);

// Draws the plot; returns the PNG path. RenderError when gnuplot is missing or fails.
std::filesystem::path make_plot(const RunData& run, const PlotOptions& options);

}  // namespace gimbal::render
