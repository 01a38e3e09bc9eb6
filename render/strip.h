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
  int rows = 0, columns = 0;       // --grid RxC; 0: render.strip.grid, else one row up to 6 tiles
  std::optional<std::string> caption;        // under the tiles; default render.strip.caption
  std::optional<std::vector<std::string>> labels;   // one per tile; default the times; {} = none
  int tile_width = 0, tile_height = 0;   // 0: render.size scaled to 270 pixels high
  bool ghost = false;
  std::optional<double> magnify;
  std::optional<double> force_scale;
  std::filesystem::path output;    // default RUN/strip.png or RUN/ghost.png
};

// The frames nearest to `times` (or `count` evenly spaced, first and last included).
std::vector<int> snapshot_frames(const RunData& run, const std::vector<double>& times, int count);

// Rows and columns for n tiles: the given ones, or one row up to 6 tiles, else about square.
// InputError when rows x columns cannot hold n.
void strip_grid(int n, int& rows, int& columns);

struct StripLayout {
  int width = 0, height = 0;
  std::vector<Viewport> tiles;     // where each snapshot goes, row by row
  std::vector<int> label_x;        // centre of each tile's label
  std::vector<int> label_y;        // top of each tile's label
  int caption_y = 0;               // top of the caption line (when caption_height > 0)
};
// n tiles of tile_w x tile_h in rows x columns, `margin` pixels around and between, a label row of
// label_height under each row of tiles, and a caption line of caption_height at the bottom.
StripLayout strip_layout(int n, int rows, int columns, int tile_w, int tile_h, int margin, int label_height,
                         int caption_height = 0);

// Writes the strip (or with options.ghost the ghost image) and returns its path. A ghost uses
// one camera for every pose: the view's camera at the last snapshot.
std::filesystem::path make_strip(const RunData& run, const StripOptions& options);

}  // namespace gimbal::render
