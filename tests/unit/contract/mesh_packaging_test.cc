// Meshes travel with the run: every file a mesh needs (OBJ materials and their textures, glTF
// buffers and images) is copied into RUN/meshes/, so the run renders from its own folder; and a
// mesh that would fail at render time (a missing buffer, a broken STL) fails at load instead,
// with the scene's file:line:col.
#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.h"
#include "render/mesh_loader.h"
#include "render/run_reader.h"
#include "solver/cli/simulate_command.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal::test {
namespace {
namespace fs = std::filesystem;

// An octahedron as glTF with its buffer in octa.bin and an image in textures/paint.png.
void write_gltf(const fs::path& dir) {
  const float v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const uint16_t t[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::ofstream bin(dir / "octa.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(v), sizeof v);
  bin.write(reinterpret_cast<const char*>(t), sizeof t);
  bin.close();
  fs::create_directories(dir / "textures");
  std::ofstream(dir / "textures" / "paint.png") << "not really a png, only copied";
  std::ofstream(dir / "octa.gltf") << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"byteLength": 120, "uri": "octa.bin"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 72}, {"buffer": 0, "byteOffset": 72, "byteLength": 48}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [-1, -1, -1], "max": [1, 1, 1]},
               {"bufferView": 1, "componentType": 5123, "count": 24, "type": "SCALAR"}],
 "images": [{"uri": "textures/paint.png"}]})";
}

// A cube as OBJ with a material library that names a texture.
void write_obj(const fs::path& dir) {
  std::ofstream(dir / "cube.obj") << "mtllib cube.mtl\nusemtl red\n"
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  std::ofstream(dir / "cube.mtl") << "newmtl red\nKd 1 0 0\nmap_Kd -bm 1 maps/red.png\n";
  fs::create_directories(dir / "maps");
  std::ofstream(dir / "maps" / "red.png") << "texture";
}

std::string scene_with(const std::string& mesh) {
  return "format: gimbal-scene/1\nbodies:\n  - name: a\n    mass: 1\n    inertia: [1, 1, 1]\n"
         "    visual: [{mesh: {file: " + mesh + "}}]\nsimulation: {end_time: 0.05, frame_rate: 30}\n";
}

TEST(MeshPackaging, GltfBuffersAndObjMaterialsAreCopiedAndTheRunLoadsItsMeshes) {
  const fs::path dir = scratch_dir("mesh_packaging");
  fs::create_directories(dir / "assets");
  write_gltf(dir / "assets");
  write_obj(dir / "assets");
  std::ofstream(dir / "scene.yaml") << "format: gimbal-scene/1\nbodies:\n"
      "  - {name: a, mass: 1, inertia: [1, 1, 1], visual: [{mesh: {file: assets/octa.gltf}}]}\n"
      "  - {name: b, mass: 1, inertia: [1, 1, 1], position: [3, 0, 0], visual: [{mesh: {file: assets/cube.obj}}]}\n"
      "simulation: {end_time: 0.05, frame_rate: 30}\n";
  SimulateArgs args;
  args.scene = (dir / "scene.yaml").string();
  args.out_dir = (dir / "run").string();
  args.quiet = true;
  ASSERT_EQ(run_simulate(args), 0);
  for (const char* f : {"meshes/octa/octa.gltf", "meshes/octa/octa.bin", "meshes/octa/textures/paint.png",
                        "meshes/cube/cube.obj", "meshes/cube/cube.mtl", "meshes/cube/maps/red.png"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  // The run without its scene's folder: the meshes load from RUN/meshes alone.
  fs::rename(dir / "assets", dir / "moved-away");
  const render::RunData run = render::read_run(dir / "run");
  render::MeshLibrary meshes;
  EXPECT_EQ(meshes.mesh(meshes.file(run.bodies[0].visuals[0].file)).triangles(), 8u);
  EXPECT_EQ(meshes.mesh(meshes.file(run.bodies[1].visuals[0].file)).triangles(), 12u);
}

std::string load_error(const fs::path& scene) {
  try {
    load_scene(scene.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshPackaging, MeshesThatWouldFailAtRenderFailAtLoad) {
  const fs::path dir = scratch_dir("mesh_checks");
  write_gltf(dir);
  fs::remove(dir / "octa.bin");
  std::ofstream(dir / "gltf.yaml") << scene_with("octa.gltf");
  const std::string e = load_error(dir / "gltf.yaml");
  EXPECT_NE(e.find("gltf.yaml:6:28: error: body 'a' visual 1 mesh: mesh file 'octa.gltf': it needs 'octa.bin', which is missing"),
            std::string::npos) << e;
  // A binary STL cut short: the header promises 12 triangles, the file holds 2.
  std::string stl(80, ' ');
  const uint32_t n = 12;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(2 * 50, '\0');
  std::ofstream(dir / "broken.stl", std::ios::binary) << stl;
  std::ofstream(dir / "stl.yaml") << scene_with("broken.stl");
  const std::string s = load_error(dir / "stl.yaml");
  EXPECT_NE(s.find("stl.yaml:6:28: error: body 'a' visual 1 mesh: mesh file 'broken.stl': "), std::string::npos) << s;
  std::ofstream(dir / "outside.gltf") << R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 1, "uri": "../x.bin"}]})";
  std::ofstream(dir / "outside.yaml") << scene_with("outside.gltf");
  EXPECT_NE(load_error(dir / "outside.yaml").find("outside its folder"), std::string::npos);
}

}  // namespace
}  // namespace gimbal::test
