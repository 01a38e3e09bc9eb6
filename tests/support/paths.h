#pragma once
// Paths of the source tree and the build tree for tests (set by tests/CMakeLists.txt).
#include <filesystem>
#include <string>

namespace gimbal::test {

inline std::filesystem::path source_dir() { return GIMBAL_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return GIMBAL_BINARY_DIR; }
inline std::filesystem::path scenes_dir() { return source_dir() / "scenes"; }
// A fresh, empty folder under the build tree for one test's output.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = binary_dir() / "test_output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gimbal::test
