#pragma once
// Mesh files through assimp (OBJ, STL, glTF, PLY, ...) and the library of every mesh a render uses:
// the unit primitives, capsules by size and files by path, each built or loaded once.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/primitives.h"

namespace gimbal::render {

// Loads one mesh file (common/mesh_file.h, the loader the scene reader checks meshes with), all its
// parts flattened into one TriMesh. RenderError naming the file when it is missing, a file it
// needs is missing, or assimp cannot read it.
TriMesh load_mesh_file(const std::filesystem::path& file);

// Mesh ids are indices into the library; ids stay valid for its lifetime.
class MeshLibrary {
 public:
  enum Builtin : int { kBox = 0, kSphere, kCylinder, kCone, kPlane, kHelix, kBuiltinCount };

  MeshLibrary();
  int capsule(float radius, float length);
  int file(const std::filesystem::path& path);   // loads on first use (the cache)
  int add(TriMesh mesh);                          // a mesh built by the caller
  // A mesh whose vertices change from frame to frame: edit it, then call touch() so the renderer
  // uploads it again.
  TriMesh& edit(int id) { return meshes_[id]; }
  void touch(int id) { ++versions_[id]; }
  unsigned version(int id) const { return versions_[id]; }
  // Unique per library object, so a renderer that outlives a library knows its meshes are stale.
  unsigned long serial() const { return serial_; }

  const TriMesh& mesh(int id) const { return meshes_[id]; }
  int size() const { return static_cast<int>(meshes_.size()); }
  int files_loaded() const { return static_cast<int>(by_file_.size()); }

 private:
  std::vector<TriMesh> meshes_;
  std::vector<unsigned> versions_;
  unsigned long serial_;
  std::map<std::string, int> by_file_;
  std::map<std::pair<float, float>, int> capsules_;
};

}  // namespace gimbal::render
