// libFuzzer harness of the run-directory reader (render/run_reader.h) and what the renderer builds
// from it without GL: read_run over model.json, trajectory.csv, outputs.csv and summary.json, the
// poses, the draw list of the first and last frames and the cameras of render.views.
// Input: the files, each after a line "@@@ NAME" (model.json, trajectory.csv, outputs.csv,
// summary.json), written to a scratch folder. A finding: a crash, a sanitizer report, a hang, or
// an exception other than RenderError and InputError (exit 4 and 2 in the CLI).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "render/draw_list.h"
#include "render/run_reader.h"
#include "render/frames.h"
#include "render/view.h"

namespace fs = std::filesystem;

namespace {

const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gimbal-fuzz-run-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const fs::path dir = scratch();
  for (const char* f : {"model.json", "trajectory.csv", "outputs.csv", "summary.json"}) fs::remove(dir / f);
  size_t pos = input.find("@@@ ");
  while (pos != std::string::npos) {
    const size_t eol = input.find('\n', pos);
    if (eol == std::string::npos) break;
    const std::string name = input.substr(pos + 4, eol - pos - 4);
    const size_t next = input.find("\n@@@ ", eol);
    const std::string body = input.substr(eol + 1, next == std::string::npos ? std::string::npos : next + 1 - (eol + 1));
    if (name == "model.json" || name == "trajectory.csv" || name == "outputs.csv" || name == "summary.json")
      std::ofstream(dir / name, std::ios::binary) << body;
    pos = next == std::string::npos ? next : next + 1;
  }
  try {
    const gimbal::render::RunData run = gimbal::render::read_run(dir);
    gimbal::render::MeshLibrary meshes;
    gimbal::render::SceneOptions options;
    options.show_joints = options.show_forces = true;
    const gimbal::render::SceneBuilder scene(run, meshes, options);
    gimbal::render::FrameScene frame;
    scene.build(0, frame);
    scene.build(run.frames() - 1, frame);
    for (const auto& panel : gimbal::render::split_view(gimbal::render::default_view(run)))
      gimbal::render::resolve_camera(panel, scene, run.frames() - 1, 4.0 / 3.0);
  } catch (const gimbal::RenderError&) {
  } catch (const gimbal::InputError&) {
  }
  return 0;
}
