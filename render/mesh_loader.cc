#include "render/mesh_loader.h"

#include <atomic>
#include <cctype>
#include <cmath>

#include <glm/geometric.hpp>

#include "common/errors.h"
#include "common/mesh_file.h"

namespace gimbal::render {
namespace fs = std::filesystem;

TriMesh load_mesh_file(const fs::path& file) {
  MeshData data;
  std::string error;
  if (!load_mesh(file, &data, &error)) throw RenderError(file.string() + ": " + error);
  TriMesh out;
  for (size_t i = 0; i + 2 < data.positions.size(); i += 3) {
    out.positions.emplace_back(data.positions[i], data.positions[i + 1], data.positions[i + 2]);
    out.normals.emplace_back(data.normals[i], data.normals[i + 1], data.normals[i + 2]);
  }
  out.indices = std::move(data.indices);
  // Files rarely promise a closed, consistently wound surface: draw both sides.
  out.closed = false;
  return out;
}

MeshLibrary::MeshLibrary() {
  static std::atomic<unsigned long> counter{0};
  serial_ = ++counter;
  meshes_.resize(kBuiltinCount);
  versions_.assign(kBuiltinCount, 0);
  meshes_[kBox] = make_box();
  meshes_[kSphere] = make_sphere();
  meshes_[kCylinder] = make_cylinder();
  meshes_[kCone] = make_cone();
  meshes_[kPlane] = make_plane();
  meshes_[kHelix] = make_helix();
}

int MeshLibrary::capsule(float radius, float length) {
  const auto key = std::make_pair(radius, length);
  const auto it = capsules_.find(key);
  if (it != capsules_.end()) return it->second;
  const int id = add(make_capsule(radius, length));
  capsules_[key] = id;
  return id;
}

int MeshLibrary::file(const fs::path& path) {
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(path, ec);
  if (ec) canon = path;
  const auto it = by_file_.find(canon.string());
  if (it != by_file_.end()) return it->second;
  const int id = add(load_mesh_file(canon));
  by_file_[canon.string()] = id;
  return id;
}

int MeshLibrary::add(TriMesh mesh) {
  meshes_.push_back(std::move(mesh));
  versions_.push_back(0);
  return static_cast<int>(meshes_.size() - 1);
}

}  // namespace gimbal::render
