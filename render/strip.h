#pragma once
// Snapshot strips (a row of frames with time labels, like a paper figure) and ghost images (the
// poses overlaid stroboscopically, older poses fainter), both composed in-process.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/gl_renderer.h"
#include "render/run_reader.h"

namespace gimbal::render {

struct StripOptions {
  // Unset fields come from render.strip (and its defaults: 5 tiles, the first of render.views).
  std::vector<double> times;       // the snapshot times; empty: `count` evenly spaced over the run
  std::optional<int> count;
  std::string view;                // one camera
  int tile_width = 0, tile_height = 0;   // 0: render.size scaled to 270 pixels high
  bool ghost = false;
  std::optional<double> magnify;
  std::filesystem::path output;    // default RUN/strip.png or RUN/ghost.png
};

// The frames nearest to `times` (or `count` evenly spaced, first and last included).
std::vector<int> snapshot_frames(const RunData& run, const std::vector<double>& times, int count);

struct StripLayout {
  int width = 0, height = 0;
  std::vector<Viewport> tiles;     // where each snapshot goes
  std::vector<int> label_x;        // centre of each tile's label
  int label_y = 0;                 // top of the labels
};
// n tiles of tile_w x tile_h in one row, `margin` pixels around and between, a label row below.
StripLayout strip_layout(int n, int tile_w, int tile_h, int margin, int label_height);

// Writes the strip (or with options.ghost the ghost image) and returns its path.
std::filesystem::path make_strip(const RunData& run, const StripOptions& options);

}  // namespace gimbal::render
