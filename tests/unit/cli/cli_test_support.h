#pragma once
// What the tests of the real `gimbal` program share: small scenes written into a test's scratch
// folder, checks that a run directory's files are whole, and a tmpfs mount for disk-full and
// read-only cases.
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/image.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace gimbal::test {

namespace fs = std::filesystem;

// A 1 m pendulum released horizontally (scenes/pendulum.yaml in short), drawn small and fast.
inline std::string pendulum_scene(double end_time, const std::string& name = "pendulum") {
  return "format: gimbal-scene/1\nname: " + name + "\nparameters: {length: 1.0}\n"
         "gravity: [0, -9.81, 0]\n"
         "bodies:\n  - {name: bob, mass: 1, inertia: [1.0e-6, 1.0e-6, 1.0e-6], position: [length, 0, 0],\n"
         "     visual: [{sphere: {radius: 0.05}}]}\n"
         "joints:\n  - {name: pivot, type: revolute, body1: ground, body2: bob, at: [0, 0, 0], axis: [0, 0, 1]}\n"
         "simulation: {end_time: " + std::to_string(end_time) + ", frame_rate: 30}\n"
         "outputs: [{reaction: pivot}, {energy: true}]\n"
         "render: {size: [64, 48], views: [front], plots: [{name: reaction, y: [pivot.fx, pivot.fy]}]}\n";
}

// A free box falling under gravity: another scene, with another name and columns.
inline std::string box_scene(double end_time) {
  return "format: gimbal-scene/1\nname: box\n"
         "bodies:\n  - {name: box, mass: 2, inertia: [0.1, 0.1, 0.1], visual: [{box: {size: [0.2, 0.2, 0.2]}}]}\n"
         "simulation: {end_time: " + std::to_string(end_time) + ", frame_rate: 30}\n"
         "render: {size: [64, 48], views: [side]}\n";
}

inline fs::path write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline nlohmann::json read_json(const fs::path& file) { return nlohmann::json::parse(read_text(file)); }

// The rows of a CSV after its header; fails the test when a line is not whole (no end of line,
// or a field count other than the header's).
inline int complete_rows(const fs::path& csv) {
  const std::string text = read_text(csv);
  if (text.empty() || text.back() != '\n') {
    ADD_FAILURE() << csv << ": does not end with a whole line";
    return -1;
  }
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto fields = [](const std::string& l) { return 1 + std::count(l.begin(), l.end(), ','); };
  const long header = fields(line);
  int rows = 0;
  while (std::getline(in, line)) {
    if (fields(line) != header) ADD_FAILURE() << csv << ": row " << rows + 1 << " has " << fields(line) << " fields";
    ++rows;
  }
  return rows;
}

// Every PNG in `folder` whole (render::check_png_complete); returns how many.
inline int complete_pngs(const fs::path& folder) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    if (e.path().extension() != ".png") continue;
    uint32_t w = 0, h = 0;
    try {
      render::check_png_complete(e.path(), &w, &h);
    } catch (const std::exception& ex) {
      ADD_FAILURE() << ex.what();
    }
    ++n;
  }
  return n;
}

// A tmpfs mounted on `dir` for the life of the object (needs CAP_SYS_ADMIN: root in a container
// usually has it); ok() false, with why(), where mounting is not permitted.
class TmpfsMount {
 public:
  TmpfsMount(const fs::path& dir, const std::string& options, bool read_only = false) : dir_(dir) {
    fs::create_directories(dir);
    if (mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, options.c_str()) == 0) ok_ = true;
    else why_ = std::strerror(errno);
  }
  ~TmpfsMount() {
    if (ok_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool ok_ = false;
  std::string why_;
};

}  // namespace gimbal::test
