#pragma once
// Files a scene names for data (tables, road profiles and grids, modal files), checked before they
// are read: a folder, a device or a file over limits::kMaxDataFileBytes is a clear error rather than
// an empty table, a hang or an exhausted memory (docs/scene_format.md, "Limits").
#include <filesystem>
#include <string>

#include "common/limits.h"

namespace gimbal {

// "" when `path` is a regular file of at most limits::kMaxDataFileBytes; else what it is instead.
inline std::string data_file_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return "not found";
  if (fs::is_directory(st)) return "is a folder, not a file";
  if (!fs::is_regular_file(st)) return "is not a regular file";
  const auto bytes = fs::file_size(path, ec);
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (bytes > limits::kMaxDataFileBytes)
    return "is " + std::to_string(bytes) + " bytes; a data file has at most " +
           std::to_string(limits::kMaxDataFileBytes >> 20) + " MiB";
  return "";
}

}  // namespace gimbal
