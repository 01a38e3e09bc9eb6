#pragma once
// Mesh files as both stages see them: the files a mesh needs besides itself (so the solver copies
// them all into the run directory), and the mesh itself through assimp (the scene reader checks
// every mesh loads, the renderer draws what it loads). OBJ, STL, PLY, glTF (.gltf/.glb) and the
// other formats assimp reads.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gimbal {

// The files `file` refers to, as written in it (relative to its folder): an OBJ's material
// libraries (mtllib) and their texture maps (map_*, bump, disp, decal, norm), a glTF's buffers and
// images (uri, data: URIs excepted). Empty for formats that are one file. `problem` gets a message
// when the file cannot be read or names a file outside its folder.
std::vector<std::string> mesh_dependencies(const std::filesystem::path& file, std::string* problem);

// A mesh file's triangles, all parts flattened (node transforms applied), smooth normals where the
// file has none (40° crease), flat ones where its normals are broken (zero or not unit).
struct MeshData {
  std::vector<float> positions, normals;   // xyz per vertex
  std::vector<uint32_t> indices;           // three per triangle
};
// Loads `file`; on failure returns false with `error` saying why (missing, unreadable by assimp,
// no triangles, a file it refers to missing).
bool load_mesh(const std::filesystem::path& file, MeshData* mesh, std::string* error);

}  // namespace gimbal
