#include "render/primitives.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace gimbal::render {
namespace {
constexpr float kPi = 3.14159265358979323846f;

void quad(TriMesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}
uint32_t vertex(TriMesh& m, glm::vec3 p, glm::vec3 n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  return static_cast<uint32_t>(m.positions.size() - 1);
}
// A disc cap at height z facing +z (up) or -z.
void cap(TriMesh& m, int slices, float z, float radius, bool up) {
  const glm::vec3 n(0, 0, up ? 1.f : -1.f);
  const uint32_t centre = vertex(m, {0, 0, z}, n);
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int i = 0; i < slices; ++i) {
    const float a = 2 * kPi * i / slices;
    vertex(m, {radius * std::cos(a), radius * std::sin(a), z}, n);
  }
  for (int i = 0; i < slices; ++i) {
    const uint32_t a = first + i, b = first + (i + 1) % slices;
    if (up) m.indices.insert(m.indices.end(), {centre, a, b});
    else m.indices.insert(m.indices.end(), {centre, b, a});
  }
}
}  // namespace

void TriMesh::append(const TriMesh& o) {
  const uint32_t base = static_cast<uint32_t>(positions.size());
  positions.insert(positions.end(), o.positions.begin(), o.positions.end());
  normals.insert(normals.end(), o.normals.begin(), o.normals.end());
  for (uint32_t i : o.indices) indices.push_back(base + i);
  closed = closed && o.closed;
}

void TriMesh::bounds(glm::vec3& lo, glm::vec3& hi) const {
  if (positions.empty()) {
    lo = hi = glm::vec3(0);
    return;
  }
  lo = hi = positions[0];
  for (const auto& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

TriMesh make_box() {
  TriMesh m;
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& n : normals) {
    // Tangents u, v with u x v = n, so c - a - b, c + a - b, c + a + b, c - a + b run counter-clockwise.
    const glm::vec3 u = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 v = glm::cross(n, u);
    const glm::vec3 c = 0.5f * n, a = 0.5f * u, b = 0.5f * v;
    const uint32_t i0 = vertex(m, c - a - b, n);  // (sequenced: argument order is unspecified)
    const uint32_t i1 = vertex(m, c + a - b, n);
    const uint32_t i2 = vertex(m, c + a + b, n);
    const uint32_t i3 = vertex(m, c - a + b, n);
    quad(m, i0, i1, i2, i3);
  }
  return m;
}

TriMesh make_sphere(int slices, int stacks) {
  TriMesh m;
  for (int j = 0; j <= stacks; ++j) {
    const float th = kPi * j / stacks;  // from +z to -z
    for (int i = 0; i <= slices; ++i) {
      const float ph = 2 * kPi * i / slices;
      const glm::vec3 p(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      vertex(m, p, p);
    }
  }
  const uint32_t row = slices + 1;
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      if (j != 0) m.indices.insert(m.indices.end(), {a, c, b});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

TriMesh make_cylinder(int slices) {
  TriMesh m;
  for (int i = 0; i <= slices; ++i) {
    const float a = 2 * kPi * i / slices;
    const glm::vec3 n(std::cos(a), std::sin(a), 0);
    vertex(m, {n.x, n.y, -0.5f}, n);
    vertex(m, {n.x, n.y, 0.5f}, n);
  }
  for (int i = 0; i < slices; ++i) quad(m, 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
  cap(m, slices, 0.5f, 1.f, true);
  cap(m, slices, -0.5f, 1.f, false);
  return m;
}

TriMesh make_cone(int slices) {
  TriMesh m;
  const float k = 1.0f / std::sqrt(2.0f);  // slope normal of a cone with radius 1, height 1
  for (int i = 0; i <= slices; ++i) {
    const float a = 2 * kPi * i / slices;
    const float am = 2 * kPi * (i + 0.5f) / slices;
    const glm::vec3 n(k * std::cos(a), k * std::sin(a), k);
    vertex(m, {std::cos(a), std::sin(a), -0.5f}, n);
    vertex(m, {0, 0, 0.5f}, glm::vec3(k * std::cos(am), k * std::sin(am), k));
  }
  for (int i = 0; i < slices; ++i) m.indices.insert(m.indices.end(), {uint32_t(2 * i), uint32_t(2 * i + 2), uint32_t(2 * i + 1)});
  cap(m, slices, -0.5f, 1.f, false);
  return m;
}

TriMesh make_capsule(float radius, float length, int slices, int stacks) {
  TriMesh m;
  const float half = std::max(0.0f, length * 0.5f - radius);  // centres of the end spheres
  // Rings from the top pole to the bottom pole: hemisphere top (stacks), hemisphere bottom (stacks).
  std::vector<std::pair<float, float>> rings;  // (theta, z offset)
  for (int j = 0; j <= stacks; ++j) rings.push_back({0.5f * kPi * j / stacks, half});
  for (int j = 0; j <= stacks; ++j) rings.push_back({0.5f * kPi + 0.5f * kPi * j / stacks, -half});
  for (const auto& [th, z0] : rings)
    for (int i = 0; i <= slices; ++i) {
      const float ph = 2 * kPi * i / slices;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      vertex(m, radius * n + glm::vec3(0, 0, z0), n);
    }
  const uint32_t row = slices + 1;
  for (size_t j = 0; j + 1 < rings.size(); ++j)
    for (int i = 0; i < slices; ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      if (j != 0) m.indices.insert(m.indices.end(), {a, c, b});                  // none at the poles
      if (j + 2 != rings.size()) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

TriMesh make_plane() {
  TriMesh m;
  m.closed = false;
  const glm::vec3 n(0, 0, 1);
  const uint32_t a = vertex(m, {-0.5f, -0.5f, 0}, n);
  const uint32_t b = vertex(m, {0.5f, -0.5f, 0}, n);
  const uint32_t c = vertex(m, {0.5f, 0.5f, 0}, n);
  const uint32_t d = vertex(m, {-0.5f, 0.5f, 0}, n);
  quad(m, a, b, c, d);
  return m;
}

TriMesh make_helix(float turns, float wire, int segments_per_turn, int wire_sides) {
  TriMesh m;
  build_helix(m, 1.0f, 1.0f, wire, turns, segments_per_turn, wire_sides);
  return m;
}

void build_helix(TriMesh& m, float radius, float length, float wire, float turns, int segments_per_turn,
                 int wire_sides) {
  m.positions.clear();
  m.normals.clear();
  m.indices.clear();
  const int segments = std::max(2, static_cast<int>(std::ceil(turns * segments_per_turn)));
  for (int s = 0; s <= segments; ++s) {
    const float u = static_cast<float>(s) / segments;
    const float a = 2 * kPi * turns * u;
    const glm::vec3 c(radius * std::cos(a), radius * std::sin(a), length * (u - 0.5f));
    const glm::vec3 tangent = glm::normalize(
        glm::vec3(-2 * kPi * turns * radius * std::sin(a), 2 * kPi * turns * radius * std::cos(a), length));
    const glm::vec3 radial(std::cos(a), std::sin(a), 0);
    const glm::vec3 binormal = glm::normalize(glm::cross(tangent, radial));
    const glm::vec3 normal = glm::cross(binormal, tangent);
    for (int k = 0; k <= wire_sides; ++k) {
      const float b = 2 * kPi * k / wire_sides;
      const glm::vec3 n = std::cos(b) * normal + std::sin(b) * binormal;
      vertex(m, c + wire * n, n);
    }
  }
  const uint32_t row = wire_sides + 1;
  for (int s = 0; s < segments; ++s)
    for (int k = 0; k < wire_sides; ++k) {
      const uint32_t a = s * row + k, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  m.closed = false;  // open wire ends
}

}  // namespace gimbal::render
