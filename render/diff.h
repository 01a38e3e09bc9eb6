#pragma once
// `gimbal diff A B`: two images, two frame folders or two run directories' renders compared with the
// metric of the golden tests (render/image.h compare_images). Frames are paired by their time (the
// PNG's "gimbal:t" text chunk that `gimbal render` writes), so renders of different time ranges
// compare the frames they share; images without a time are paired by file name. Comparing two
// frames of different times is an error, not a comparison.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/image.h"

namespace gimbal::render {

// InputError for tolerances no image can meet or that mean nothing (negative, NaN, above 255, a
// fraction above 1).
void check_diff_options(const DiffOptions& options);

// Which limits a failed comparison broke, e.g. "12.5% of pixels differ by more than 2 (limit 0.1%)".
std::string failed_limits(const DiffResult& result, const DiffOptions& options);

struct PathDiff {
  std::string name;                // A's relative path ("side/000003.png"), or B's when only in B
  std::string name_b;              // B's, when it differs from A's (paired by time)
  std::optional<double> time;
  DiffResult result;
  enum Side { kBoth, kOnlyA, kOnlyB } side = kBoth;
  bool pass() const { return side == kBoth && result.pass; }
};

struct DiffReport {
  std::vector<PathDiff> images;
  bool by_time = false;            // paired by frame time (else by file name)
  int failed() const;
};

// Compares A and B (files, or every PNG under two folders). Diff images of failing pairs go under
// diff_dir (a file path when A and B are files); none are written when it is empty, and it may not
// lie inside A or B (InputError). Prints one line per image to stdout unless quiet. Uses up to
// `threads` threads (0: every core). RenderError for unreadable inputs.
DiffReport diff_paths(const std::filesystem::path& a, const std::filesystem::path& b, const DiffOptions& options,
                      const std::filesystem::path& diff_dir, bool quiet, int threads = 0);

}  // namespace gimbal::render
