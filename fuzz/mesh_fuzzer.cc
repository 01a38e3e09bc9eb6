// libFuzzer harness of the mesh path: a mesh file of a run directory through load_mesh_file
// (assimp, then the flattening, normals and the flat-normal fallback of render/mesh_loader.cc).
// Input: one byte choosing the format by its extension (obj, stl, ply, gltf, glb), then the file.
// A finding: a crash, a sanitizer report, a hang, or an exception other than RenderError.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "render/mesh_loader.h"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kExtensions[] = {".obj", ".stl", ".ply", ".gltf", ".glb"};
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gimbal-fuzz-mesh-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  const fs::path file = dir / (std::string("mesh") + kExtensions[data[0] % 5]);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  try {
    const gimbal::render::TriMesh mesh = gimbal::render::load_mesh_file(file);
    // every index names a vertex: what the renderer uploads
    for (uint32_t i : mesh.indices)
      if (i >= mesh.positions.size()) __builtin_trap();
  } catch (const gimbal::RenderError&) {
  }
  fs::remove(file);
  return 0;
}
