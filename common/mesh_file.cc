#include "common/mesh_file.h"

#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace gimbal {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The rest of an OBJ/MTL statement after its keyword: a file name, possibly with spaces; options
// of texture maps (-bm 1, -o u v w, ...) come before the name, which is the last word.
std::string statement_file(const std::string& rest, bool texture) {
  std::string s = rest;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  s = s.substr(b);
  if (texture) {
    const size_t space = s.find_last_of(" \t");
    if (space != std::string::npos) s = s.substr(space + 1);
  }
  std::replace(s.begin(), s.end(), '\\', '/');
  return s;
}

void obj_dependencies(const fs::path& file, std::vector<std::string>& out) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key != "mtllib") continue;
    std::string rest;
    std::getline(ls, rest);
    const std::string mtl = statement_file(rest, false);
    if (mtl.empty()) continue;
    out.push_back(mtl);
    std::ifstream min(file.parent_path() / mtl);
    std::string mline;
    while (std::getline(min, mline)) {
      std::istringstream ms(mline);
      std::string k;
      ms >> k;
      const std::string lk = lower(k);
      if (lk.rfind("map_", 0) != 0 && lk != "bump" && lk != "disp" && lk != "decal" && lk != "norm") continue;
      std::string r;
      std::getline(ms, r);
      const std::string tex = statement_file(r, true);
      if (!tex.empty()) out.push_back((fs::path(mtl).parent_path() / tex).lexically_normal().generic_string());
    }
  }
}

void gltf_dependencies(const fs::path& file, std::vector<std::string>& out, std::string* problem) {
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    *problem = "not valid glTF JSON (" + std::string(e.what()) + ")";
    return;
  }
  for (const char* list : {"buffers", "images"}) {
    if (!j.contains(list) || !j[list].is_array()) continue;
    for (const auto& e : j[list]) {
      if (!e.is_object() || !e.contains("uri") || !e["uri"].is_string()) continue;
      const std::string uri = e["uri"];
      if (uri.rfind("data:", 0) == 0) continue;
      std::string path;   // URIs are percent-encoded
      for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
          path += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          path += uri[i];
        }
      }
      out.push_back(path);
    }
  }
}

}  // namespace

std::vector<std::string> mesh_dependencies(const fs::path& file, std::string* problem) {
  std::vector<std::string> out;
  const std::string ext = lower(file.extension().string());
  if (ext == ".obj") obj_dependencies(file, out);
  else if (ext == ".gltf") gltf_dependencies(file, out, problem);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  for (const auto& d : out) {
    const fs::path p = fs::path(d).lexically_normal();
    if (p.is_absolute() || (!p.empty() && *p.begin() == ".."))
      *problem = "refers to '" + d + "' outside its folder (keep the files a mesh needs next to it or below it)";
  }
  return out;
}

namespace {
void add_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, MeshData& out) {
  const aiMatrix4x4 xf = parent * node->mTransformation;
  aiMatrix3x3 nxf(xf);
  nxf.Inverse().Transpose();
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const uint32_t base = static_cast<uint32_t>(out.positions.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = xf * mesh->mVertices[v];
      aiVector3D n = mesh->mNormals ? nxf * mesh->mNormals[v] : aiVector3D(0, 0, 1);
      n.Normalize();
      out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
      out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.indices.insert(out.indices.end(), {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) add_node(scene, node->mChildren[c], xf, out);
}

// Files with zero or broken normals (STL often stores zeros): flat faces with their own normals.
void flatten_if_broken(MeshData& m) {
  bool bad = false;
  for (size_t i = 0; i + 2 < m.normals.size(); i += 3) {
    const float l = std::sqrt(m.normals[i] * m.normals[i] + m.normals[i + 1] * m.normals[i + 1] + m.normals[i + 2] * m.normals[i + 2]);
    bad = bad || !(std::abs(l - 1.0f) < 1e-3f);
  }
  if (!bad) return;
  MeshData flat;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    float p[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) p[k][c] = m.positions[size_t(m.indices[t + size_t(k)]) * 3 + size_t(c)];
    const float u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const float v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) for (float& c : n) c /= l;
    else { n[0] = n[1] = 0; n[2] = 1; }
    for (int k = 0; k < 3; ++k) {
      flat.indices.push_back(uint32_t(flat.positions.size() / 3));
      flat.positions.insert(flat.positions.end(), p[k], p[k] + 3);
      flat.normals.insert(flat.normals.end(), n, n + 3);
    }
  }
  m = std::move(flat);
}
}  // namespace

bool load_mesh(const fs::path& file, MeshData* mesh, std::string* error) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    *error = "mesh file not found";
    return false;
  }
  // The formats of docs/scene_format.md only: assimp would otherwise pick any of its ~40 importers
  // by the file's contents.
  std::string ext = file.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj" && ext != ".stl" && ext != ".ply" && ext != ".gltf" && ext != ".glb") {
    *error = "not a mesh format Gimbal reads (expected .obj, .stl, .ply, .gltf or .glb)";
    return false;
  }
  std::string problem;
  const auto needs = mesh_dependencies(file, &problem);
  if (!problem.empty()) {
    *error = problem;
    return false;
  }
  for (const auto& d : needs)
    if (!fs::is_regular_file(file.parent_path() / d, ec)) {
      *error = "it needs '" + d + "', which is missing (looked for " + (file.parent_path() / d).string() + ")";
      return false;
    }
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                         aiProcess_SortByPType | aiProcess_ValidateDataStructure;  // assimp's own index check
  aiPropertyStore* props = aiCreatePropertyStore();
  aiSetImportPropertyFloat(props, AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 40.0f);
  const aiScene* scene = aiImportFileExWithProperties(file.c_str(), flags, nullptr, props);
  aiReleasePropertyStore(props);
  if (!scene || !scene->mRootNode) {
    *error = "cannot read mesh (" + std::string(aiGetErrorString()) + ")";
    return false;
  }
  MeshData out;
  add_node(scene, scene->mRootNode, aiMatrix4x4(), out);
  aiReleaseImport(scene);
  if (out.indices.empty()) {
    *error = "mesh has no triangles";
    return false;
  }
  for (float x : out.positions)
    if (!std::isfinite(x)) {
      *error = "mesh has a vertex that is not a finite number";
      return false;
    }
  flatten_if_broken(out);
  *mesh = std::move(out);
  return true;
}

}  // namespace gimbal
