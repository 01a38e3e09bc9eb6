#pragma once
// `gimbal diff A B`: two images, two frame folders or two run directories' renders compared with the
// metric of the golden tests (render/image.h compare_images).
#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"

namespace gimbal::render {

struct PathDiff {
  std::string name;                // relative path of the image
  DiffResult result;
  bool missing = false;            // in A but not in B, or the other way round
};

// Compares A and B (files, or every PNG under two folders by relative path). Writes a diff image
// for each failing pair into diff_dir (a file path when A and B are files). Prints one line per
// image to stdout unless quiet. Returns every comparison; RenderError for unreadable inputs.
std::vector<PathDiff> diff_paths(const std::filesystem::path& a, const std::filesystem::path& b,
                                 const DiffOptions& options, const std::filesystem::path& diff_dir, bool quiet);

}  // namespace gimbal::render
